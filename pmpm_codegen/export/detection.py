"""Constants of the C controller's fault detection (templates/pmpm_controller.c.j2, docs/design-notes.md).

Two residuals, each cheap enough for the valve board (no trigonometry, no power, no extra generated
function in ARC/DRC mode):

- **pressure residual** (per muscle, Eq. 4): the measured pressure change over one sample against
  Ts * p_dot predicted by Eq. 4 with the nominal lambda_a, lambda_b, the flow the valves were
  commanded (``q`` of the command that acted in that interval: the command of two samples ago, the
  loop's one-sample computation delay), the volume V(eps) and V' = dV/dx_m J_p theta_dot of the
  model. The kinematics are the model's linearised about the home posture, x_m = x_m0 + J_p0 theta
  (the volume and force formulas are the model's, exact). Leaky sums: R = a R + r, S = a S + |Ts p_dot|;
  a fault when |R| > P_ABS + P_REL S. Sensor noise telescopes in R (a sum of differences), model
  errors grow with S: hence a relative and an absolute part.
- **torque residual** (roll and pitch): the channel torque of the measured pressures at the measured
  posture (J_p0^T F(p, eps), linearised kinematics, the model's force) minus I_c0 theta_ddot + c_s0
  theta_dot of the observer's estimates, minus a slow baseline (time constant TAU_BASE_S) that takes
  up the static load (gravity, friction, hysteresis, force-model error, the linearisation); a fault
  when |r| > TAU_ABS for TAU_COUNT samples in a row. It sees a posture sensor that no longer follows
  the platform the muscles are moving (frozen, drifting).

Thresholds were set from 100 Monte Carlo draws of step and sine per law (docs/design-notes.md,
"Fault detection") and checked on another 100 (``pmpm-codegen faults`` reports false alarms).
"""

from __future__ import annotations

from ..model import actuator, exact

#: residual filter and thresholds (see the module docstring); HOLD_CLEAR: samples with both residuals
#: inside their bands before a hold ends
THRESHOLDS = {
    "p_leak": 0.9,  # -, a of the leaky sums (time constant Ts / (1 - a) = 50 ms)
    "p_abs": 8000.0,  # Pa
    "p_rel": 0.4,  # -
    "tau_abs": None,  # N m; None: the config's bound of the fast task disturbance, max(robust.d_p_max)
    "tau_count": 3,  # samples
    "tau_base_s": 0.5,  # s
    "hold_clear": 40,  # samples (0.2 s)
    "arm_s": 0.2,  # s, after a (re)start: residuals computed, not judged (observer and flow-history transient)
    "resume_tau_s": 0.5,  # s, the return from the held posture to the reference after a hold
}


def tau_abs(si: dict) -> float:
    """The torque residual's threshold, N m: muscle friction and hysteresis breaking away hold the
    platform while the torque builds up, the very signature of a frozen sensor, so the band is the
    config's declared bound of that fast disturbance (robust.d_p_max) unless THRESHOLDS sets one."""
    v = THRESHOLDS["tau_abs"]
    return float(v if v is not None else max(si["design"]["d_p_max"]))


def context(si: dict) -> dict:
    """Template values: the thresholds and the model at the home posture (theta = 0)."""
    from ..design import model_at

    m = model_at(si).home()  # exact arithmetic (model.exact): these are coefficients of the generated C
    L0 = si["muscle"]["nominal_length"]
    Ts = si["control"]["sample_time"]
    Jp = m["J_p"]
    Ip = m["I_p"]
    nq = si["derived"]["n_q"]
    t = THRESHOLDS
    vk, cos2 = actuator.volume_constants(si)
    # the ctest's roll check: the muscle forces of a pure roll torque at home, T0^-1 e_roll (T0 the actuation
    # map: J_p0^T, its pretension row the mean force for roll_pitch_pretension); entries at round-off of
    # the largest (a muscle without a roll arm, as in configs/twisted_rpy.toml) are exactly 0
    T0 = [list(col) for col in exact.columns(Jp)]
    if si["control"]["channels"] != "roll_pitch_yaw":
        T0[2] = [1.0 / 3.0] * 3
    alloc = exact.solve(T0, [1.0, 0.0, 0.0])
    big = max(abs(x) for x in alloc)
    alloc = [0.0 if abs(x) < 1e-9 * big else x for x in alloc]
    return {
        "roll_alloc": alloc,
        "det_one0": [1.0 - e for e in m["eps"]],  # 1 - eps at home
        "det_jpl": [x / L0 for row in Jp for x in row],  # row-major: J_p0[i][j] / L0 = d eps_i / d theta_j
        "det_jp0": [x for row in Jp for x in row],  # row-major: J_p0[i][j] = d x_m,i / d theta_j (the ctest)
        "det_ic0": [x for row in Ip[:nq] for x in row[:nq]],  # row-major
        "det_cs0": list(si["derived"]["beta_p_nominal"][:3]),

        "det_p_leak": t["p_leak"],
        "det_p_abs": t["p_abs"],
        "det_p_rel": t["p_rel"],
        "det_tau_abs": tau_abs(si),
        "det_tau_count": int(t["tau_count"]),
        "det_tau_beta": Ts / t["tau_base_s"],
        "det_hold_clear": int(t["hold_clear"]),
        "det_arm": int(round(t["arm_s"] / Ts)),
        # a reference step beyond this in one sample is smoothed: twice the largest step of a reference
        # moving at limits.reference_rate_max (the commanded reference and the return each moving at it)
        "det_jump": 2.0 * si["limits"]["reference_rate_max"] * Ts,
        "det_resume_tau": t["resume_tau_s"],
        "det_resume_decay": exact.exp(-Ts / t["resume_tau_s"]),
        # Eq. 2 and the volume, the model's (docs/model.md): F = p (a (1 - k eps)^2 - b) + c0 + c1 eps + c2 eps^2,
        # V = vk (1 - eps) (1 - (1 - eps)^2 cos^2 a0) + V_dead with vk = pi r0^2 L0 / sin^2 a0
        "det_vk": vk,
        "det_flow": Ts * si["nominal"]["lambda_b"] * si["air"]["gas_constant"] * si["air"]["temperature"],
        "det_work": Ts * si["nominal"]["lambda_a"] * vk,
        "det_cos2": cos2,
        "det_vdead": si["muscle"]["dead_volume"],
        "det_patm": si["air"]["atmospheric_pressure"],
    }
