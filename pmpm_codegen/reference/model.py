"""The oracle's model and law in one object: the configuration read into attributes, the design vector, and the
parts (kinematics, actuator, law, plant) as mixins."""

from __future__ import annotations

import math

import numpy as np

from .actuator import Actuator
from .kinematics import Kinematics
from .law import Law
from .pid import Pid
from .plant import Plant


class Reference(Kinematics, Actuator, Law, Pid, Plant):
    """The model and the ARC law of the paper (and the PID baseline) as specified in docs/model.md, in numpy."""

    def __init__(self, si: dict):
        self.si = si
        d = si["derived"]
        g = si["geometry"]
        pl = si["platform"]
        m = si["muscle"]
        v = si["valve"]
        a = si["air"]
        c = si["control"]
        ds = si["design"]

        self.n_q = int(d["n_q"])
        self.nbp = 3 + self.n_q
        self.channels = c["channels"]
        self.variant = c.get("arc_variant", "paper")
        self.acceleration = c.get("acceleration", "observer")
        self.pretension = float(c["pretension"])
        self.smooth = float(c["smooth_abs"])
        self.Ts = float(c["sample_time"])

        # geometry (Fig. 1)
        rb, rp, h = float(g["base_radius"]), float(g["platform_radius"]), float(g["pole_height"])
        phi = np.asarray(d["base_angles"], float)
        psi = np.asarray(d["platform_angles"], float)
        self.b = np.stack([rb * np.cos(phi), rb * np.sin(phi), -h * np.ones(3)], axis=1)  # rows = joints
        self.p_plat = np.stack([rp * np.cos(psi), rp * np.sin(psi), np.zeros(3)], axis=1)

        # platform (Eq. 1)
        self.I_b = np.asarray(pl["inertia"], float)
        self.unit_mass = float(pl["unit_mass"])
        self.c_s_nominal = np.asarray(pl["joint_damping"], float)
        self.yaw_stiffness = float(pl["yaw_stiffness"])
        self.yaw_preload = float(pl["yaw_preload"])

        # muscle (Eq. 2) and volume
        self.L0 = float(m["nominal_length"])
        self.l_fit = float(m["fitting_length"])
        self.r0 = float(m["inner_radius"])
        self.alpha0 = float(d["braid_angle"])
        self.fa, self.fb, self.fk = float(m["force_a"]), float(m["force_b"]), float(m["force_k"])
        self.c0, self.c1, self.c2 = (float(x) for x in m["rubber_force"])
        self.V_dead = float(m["dead_volume"])

        # air and valve (Eq. 3)
        self.R = float(a["gas_constant"])
        self.T_air = float(a["temperature"])
        self.kappa = float(a["kappa"])
        self.p_atm = float(a["atmospheric_pressure"])
        self.p_supply = float(a["supply_pressure"])  # gauge
        self.p_s_abs = float(d["supply_pressure_abs"])
        self.A_e = float(v["effective_area"])
        k = self.kappa
        self.C1 = math.sqrt(k / self.R * (2.0 / (k + 1.0)) ** ((k + 1.0) / (k - 1.0)))
        self.C2 = math.sqrt(2.0 * k / (self.R * (k - 1.0)))
        self.P_cr = (2.0 / (k + 1.0)) ** (k / (k - 1.0))
        self.K_floor = float(v["flow_gain_floor"]) * self.A_e * self.p_s_abs * self.C1 / math.sqrt(self.T_air)

        # parameters and their bounds
        self.beta_p_min = np.asarray(d["beta_p_min"], float)
        self.beta_p_max = np.asarray(d["beta_p_max"], float)
        self.beta_p_nominal = np.asarray(d["beta_p_nominal"], float)
        self.beta_tau_min = np.asarray(d["beta_tau_min"], float)
        self.beta_tau_max = np.asarray(d["beta_tau_max"], float)
        self.beta_tau_nominal = np.asarray(d["beta_tau_nominal"], float)

        # gains (design): the generated defaults; a call given a ``design`` vector uses that instead
        self._design_default = ds
        self._set_design(ds)

        # observer (Eq. 26)
        self.w_obs = float(si["observer"]["bandwidth"])
        self._Phi, self._L = self._observer_gains()

    # the runtime design vector, as docs/model.md lists it: field, size
    def _design_fields(self):
        nq, nbp = self.n_q, self.nbp
        return (
            ("kc", nq),
            ("k2", nq),
            ("k3", 3),
            ("gamma_p", nbp),
            ("gamma_tau", 9),
            ("eps2", nq),
            ("eps3", 3),
            ("d_p_max", nq),
            ("d_3_max", 3),
            ("observer_gain", 3),
            ("pressure_filter", 1),
        )

    def _set_design(self, ds):
        """Take the design from a dict of fields or from a flat design vector."""
        if not isinstance(ds, dict):
            v, ds, off = np.asarray(ds, float).ravel(), {}, 0
            for name, n in self._design_fields():
                ds[name] = v[off : off + n]
                off += n
        self.kc = np.asarray(ds["kc"], float)
        self.k2 = np.asarray(ds["k2"], float)
        self.k3 = np.asarray(ds["k3"], float)
        self.eps2 = np.asarray(ds["eps2"], float)
        self.eps3 = np.asarray(ds["eps3"], float)
        self.d_p_max = np.asarray(ds["d_p_max"], float)
        self.d_3_max = np.asarray(ds["d_3_max"], float)
        self.gamma_p = np.asarray(ds["gamma_p"], float)
        self.gamma_tau = np.asarray(ds["gamma_tau"], float)
