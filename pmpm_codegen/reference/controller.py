"""The oracle's controller step: pmpm_ctrl_step as docs/model.md describes it ("The controller step")."""

from __future__ import annotations

import numpy as np

from ..config import FAULT_RETURN_DEFAULT
from ..export.detection import THRESHOLDS, return_ramp_samples
from .common import STATUS, _f
from .model import Reference


class ReferenceController:
    """Mirrors pmpm_ctrl_step of docs/model.md ("The controller step")."""

    def __init__(self, si: dict, adapt: bool = True, design=None):
        self.ref = Reference(si)
        self.adapt = 1.0 if adapt else 0.0
        self.design = None if design is None else _f(design)  # flat design vector; None: the generated one
        self.observer_gain = None if design is None else self.design[-4:-1]
        self.p_filter = float(si["design"]["pressure_filter"][0] if design is None else self.design[-1])
        r = self.ref
        d = si["derived"]
        lim = si["limits"]
        self.n_q = r.n_q
        self.angle_reject = float(d["angle_reject"])
        self.p_reject = (float(lim["pressure_reject"][0]), float(lim["pressure_reject"][1]))
        self.p_supply = float(si["air"]["supply_pressure"])
        ws = np.asarray(d["workspace"], float)[: self.n_q]
        self.yd_lo, self.yd_hi = ws[:, 0], ws[:, 1]
        self.rate_max = float(lim["reference_rate_max"])
        self.accel_max = float(lim["reference_accel_max"])
        self.jerk_max = float(lim["reference_jerk_max"])
        self.reset_after = int(si["observer"]["reset_after"])
        # the reference's continuity and the return to the commanded one (pmpm_codegen/export/detection.py)
        self.Ts = float(si["control"]["sample_time"])
        self.resume_tau = float(THRESHOLDS["resume_tau_s"])
        self.resume_decay = float(np.exp(-self.Ts / self.resume_tau))
        self.jump = 2.0 * self.rate_max * self.Ts
        # a return starts from rest: its rate limit grows from 0 by rate_max / return_ramp a sample
        self.return_ramp = return_ramp_samples(si)
        self.return_step = self.rate_max / self.return_ramp
        # control.fault_return "guarded": the returning reference waits at the workspace's edge
        self.guarded = si["control"].get("fault_return", FAULT_RETURN_DEFAULT) == "guarded"
        self.reset()

    def reset(self):
        r = self.ref
        self.beta_p = r.beta_p_nominal.copy()
        self.beta_tau = r.beta_tau_nominal.copy()
        self.q_prev = np.zeros(3)
        self.p_f = np.zeros(3)
        self.xe = np.zeros(9)
        self.duty = np.zeros(6)
        self.status = 0
        self.invalid_count = 0
        self.initialised = False
        self.resume_off = np.zeros(self.n_q)
        self.yd_prev = np.zeros(self.n_q)
        self.ret_n = self.return_ramp  # no return under way

    def _out(self, extra=None):
        o = {
            "duty": self.duty.copy(),
            "status": int(self.status),
            "beta_p": self.beta_p.copy(),
            "beta_tau": self.beta_tau.copy(),
            "xe": self.xe.copy(),
            "q_prev": self.q_prev.copy(),
        }
        if extra:
            o.update(extra)
        return o

    def step(self, theta, p, yd, yd_dot, yd_ddot, yd_dddot) -> dict:
        """One controller sample: validate, condition, observe, run the law, commit (docs/model.md 1-5)."""
        r = self.ref
        theta, p = _f(theta), _f(p)
        refs = [_f(yd), _f(yd_dot), _f(yd_ddot), _f(yd_dddot)]
        status = 0
        # 1. validate
        if not np.all(np.isfinite(theta)) or np.any(np.abs(theta) > self.angle_reject):
            status |= STATUS["THETA_INVALID"]
        if not np.all(np.isfinite(p)) or np.any(p < self.p_reject[0]) or np.any(p > self.p_reject[1]):
            status |= STATUS["PRESSURE_INVALID"]
        if not all(np.all(np.isfinite(x)) for x in refs):
            status |= STATUS["REFERENCE_INVALID"]
        if status:
            self.duty = np.zeros(6)
            self.q_prev = np.zeros(3)
            self.invalid_count += 1
            self.status = status
            return self._out()
        # 2. condition
        pc = np.minimum(np.maximum(p, 0.0), self.p_supply)
        if np.any(pc != p):
            status |= STATUS["PRESSURE_CLAMPED"]
        lims = [
            (self.yd_lo, self.yd_hi),
            (-self.rate_max, self.rate_max),
            (-self.accel_max, self.accel_max),
            (-self.jerk_max, self.jerk_max),
        ]
        refs_c = [np.minimum(np.maximum(x, lo), hi) for x, (lo, hi) in zip(refs, lims)]
        edge = refs_c[0] != refs[0]  # a posture held at the workspace edge: its derivatives are zero
        refs_c[1:] = [np.where(edge, 0.0, x) for x in refs_c[1:]]
        clamped = any(np.any(a != b) for a, b in zip(refs, refs_c))
        # 3. observer
        if (not self.initialised) or self.invalid_count > self.reset_after:
            # back after a rejected burst: the reference returns from rest at the posture (below), however near
            self.resume_off = theta[: self.n_q] - refs_c[0] if self.initialised else np.zeros(self.n_q)
            self.yd_prev = theta[: self.n_q].copy() if self.initialised else refs_c[0].copy()
            self.xe = np.concatenate([theta, np.zeros(6)])
            if self.initialised:
                self.ret_n = 0  # a return starts (not at init)
            self.initialised = True
            status |= STATUS["OBSERVER_RESET"]
        else:
            self.xe = r.observer(self.xe, theta, self.observer_gain)
        self.invalid_count = 0
        # the pressure filter, restarted with the observer
        if status & STATUS["OBSERVER_RESET"]:
            self.p_f = pc.copy()
        else:
            self.p_f = self.p_f + self.p_filter * (pc - self.p_f)
        pc = self.p_f.copy()
        # the reference's continuity: a step beyond `jump` starts from the last reference and returns as
        # y_d + o e^(-t/tau) with its derivatives, the rate o/tau limited so that the returning reference's own,
        # y_d' - o/tau, stays within lim (linear there): 0 on a channel that steps, then growing to rate_max
        o = self.resume_off.copy()
        step = np.abs(refs_c[0] + o - self.yd_prev) > self.jump
        o = np.where(step, self.yd_prev - refs_c[0], o)
        clamped = clamped or bool(np.any(step))
        lim = self.rate_max
        if self.ret_n < self.return_ramp:
            lim = self.ret_n * self.return_step
            self.ret_n += 1
        lim = np.where(step, 0.0, lim)  # a channel that steps returns from rest
        if np.any(step):
            self.ret_n = 1  # and every channel's limit grows from the next sample
        w = 1.0 / self.resume_tau
        returning = o != 0.0  # a channel without an offset is the commanded reference as it is
        if self.guarded:  # y_d + o follows the commanded motion: it waits at the workspace's edge instead of passing it
            oc = np.minimum(np.maximum(o, self.yd_lo - refs_c[0]), self.yd_hi - refs_c[0])
            lim = np.where(returning & (oc != o), 0.0, lim)
            o = np.where(returning, oc, o)
        u = o * w - refs_c[1]
        lin = returning & (np.abs(u) > lim)
        v = np.where(returning, refs_c[1] + np.where(lin, np.sign(u) * lim, u), 0.0)
        vi = np.where(lin, 0.0, v)
        refs_c = [refs_c[0] + o, refs_c[1] - v, refs_c[2] + vi * w, refs_c[3] - vi * w**2]
        self.resume_off = np.where(lin, o - v * self.Ts, np.where(np.abs(o) > 1e-7, o * self.resume_decay, 0.0))
        self.yd_prev = refs_c[0].copy()
        if clamped:
            status |= STATUS["REFERENCE_CLAMPED"]
        # 4. law
        try:
            with np.errstate(all="ignore"):
                law = r.arc_step(
                    theta,
                    self.xe[3:6],
                    self.xe[6:9],
                    pc,
                    *refs_c,
                    self.beta_p,
                    self.beta_tau,
                    self.q_prev,
                    self.adapt,
                    self.design,
                )
            finite = all(np.all(np.isfinite(np.asarray(v))) for v in law.values())
            law["yd_ddot_law"] = refs_c[2]  # the law's reference acceleration (the returning one's): the detector's
        except np.linalg.LinAlgError:
            law, finite = {}, False
        # 5. commit
        if not finite:
            self.duty = np.zeros(6)
            self.q_prev = np.zeros(3)
            status |= STATUS["NUMERIC"]
        else:
            self.duty = np.minimum(np.maximum(np.concatenate([law["u_in"], law["u_out"]]), 0.0), 1.0)
            self.q_prev = law["q_applied"].copy()
            self.beta_p = law["beta_p_next"].copy()
            self.beta_tau = law["beta_tau_next"].copy()
            if np.any(self.duty == 1.0):
                status |= STATUS["DUTY_SATURATED"]
            at_bound = (
                np.any(self.beta_p == r.beta_p_min)
                or np.any(self.beta_p == r.beta_p_max)
                or np.any(self.beta_tau == r.beta_tau_min)
                or np.any(self.beta_tau == r.beta_tau_max)
            )
            if at_bound:
                status |= STATUS["PARAM_AT_BOUND"]
        self.status = status
        return self._out(law)
