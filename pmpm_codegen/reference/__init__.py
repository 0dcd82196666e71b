"""Independent numerical oracle (numpy only) for the pmpm-codegen controller.

This module is written from the paper (``../shared/seed-paper.txt``: Zhu, Tao et al., "Adaptive
robust posture control of a pneumatic muscles driven parallel manipulator") and from
``docs/model.md`` alone -- it does not read the SymPy/CasADi model or the generated code -- so that
the generated functions can be checked against it. Equation numbers are the paper's.

Conventions (docs/model.md):

- angles in rad, lengths in m, forces in N, torques in N m, mass flows in kg/s;
- muscle pressures ``p`` are *gauge*; ``p_abs = p + p_atm`` enters the flow function (Eq. 3) and the
  pressure dynamics (Eq. 4);
- ``S`` selects the first ``n_q`` task channels (2 for ``roll_pitch_pretension``, 3 for
  ``roll_pitch_yaw``);
- ``sabs(x) = sqrt(x^2 + s^2)`` is the smooth |x| of the robust bounds.

Derivatives (``J_p_dot`` and the partial derivatives of ``tau_d``) are computed by the complex-step
method (step 1e-30), accurate to machine precision; every function on that path is written to
accept complex arrays (no ``abs``, no ``norm``, no ``min``/``max``). The kinematic Jacobian ``J`` is
built from the cross-product formula and ``J_p = J G``; the inertia uses the paper's literal
``I_p = G^T (R I_b R^T + J^T M J) G``.

Array functions of the kinematics and of ``tau_d`` accept leading batch dimensions (``theta`` of
shape ``(..., 3)``), which is how all complex-step directions are evaluated in one call.

The parts, one module each: common (status bits, helpers), kinematics, actuator, law, pid (the PID baseline), plant,
model (the ``Reference`` object that joins them), controller (``ReferenceController``) and predictor
(``PosturePredictor``: the posture from the measured pressures, the fault detection's angle check).
"""

from .common import STATUS, sabs
from .controller import ReferenceController
from .model import Reference
from .plant import plant_rk4
from .predictor import PosturePredictor

__all__ = ["STATUS", "PosturePredictor", "Reference", "ReferenceController", "plant_rk4", "sabs"]
