"""Constants of the C controller's fault detection (templates/src/pmpm_controller.c.j2, docs/design-notes.md).

Two residuals, each cheap enough for the valve board (no trigonometry, no power, no extra generated
function in ARC/DRC mode):

- **pressure residual** (per muscle, Eq. 4): the measured pressure change over one sample against
  Ts * p_dot predicted by Eq. 4 with the nominal lambda_a, lambda_b, the flow the valves were
  commanded (``q`` of the command that acted in that interval: the command of two samples ago, the
  loop's one-sample computation delay), the volume V(eps) and V' = dV/dx_m J_p theta_dot of the
  model. The kinematics are the model's linearised about the home posture, x_m = x_m0 + J_p0 theta
  (the volume and force formulas are the model's, exact). Leaky sums R = a R + r and S;
  a fault when |R| > P_ABS + S, S = a S + p_rel |Ts p_dot| + p_w |its volume work's part|. Sensor noise
  telescopes in R (a sum of differences), model errors grow with the prediction: hence relative parts and
  an absolute one; p_rel and p_w from the declared uncertainty (``p_rel``; p_w follows the reference's
  motion from ``p_work_quiet`` to ``p_work``, as the torque band does).
- **torque residual** (roll and pitch): the channel torque of the measured pressures at the measured
  posture (J_p0^T F(p, eps), linearised kinematics, the model's force) minus I_c0 theta_ddot + c_s0
  theta_dot of the observer's estimates, minus a slow baseline (time constant TAU_BASE_S) that takes
  up the static load (gravity, friction, hysteresis, force-model error, the linearisation); a fault
  when |r| > TAU_ABS + E for TAU_COUNT samples in a row, E the band's motion part (``motion_band``: the
  model errors that move with the reference faster than the baseline follows). It sees a posture sensor
  that no longer follows the platform the muscles are moving (frozen, drifting).

P_ABS, the leak and the counts were set from 100 Monte Carlo draws of step and sine per law
(docs/design-notes.md, "Fault detection"); the bands' motion parts from the working envelope
("Fault detection over the envelope"). ``pmpm-codegen faults`` counts false alarms over the envelope's
trajectories on 100 further draws and every stressor.
"""

from __future__ import annotations

import math

from ..design import model_at
from ..model import actuator, exact

#: residual filter and thresholds (see the module docstring); HOLD_CLEAR: samples with both residuals
#: inside their bands before a hold ends
THRESHOLDS = {
    "p_leak": 0.9,  # -, a of the leaky sums (time constant Ts / (1 - a) = 50 ms)
    "p_abs": 8000.0,  # Pa
    "p_rel": None,  # -; None: derived from the declared uncertainty, p_rel(si)
    "tau_abs": None,  # N m; None: the config's bound of the fast task disturbance, max(robust.d_p_max)
    "tau_count": 3,  # samples
    "tau_base_s": 0.5,  # s
    "hold_clear": 40,  # samples (0.2 s)
    "arm_s": 0.2,  # s, after a (re)start: residuals computed, not judged (observer and flow-history transient)
    "resume_tau_s": 0.5,  # s, the return from the held posture to the reference after a hold
    "resume_ramp_s": 0.1,  # s, the command's ramp from 0 to the law's after a hold
    "return_ramp_s": 0.5,  # s, a returning reference's rate limit grows from 0 to limits.reference_rate_max over it
}

#: The supply shut-off valve's latch (config [shutoff]; templates/src/pmpm_controller.c.j2 supply_guard): in a hold
#: (every valve shut) a reading that moves by more than SHUTOFF_CUT_STEP (Pa) in each of SHUTOFF_CUT_COUNT samples in
#: a row and by SHUTOFF_CUT_RISE (Pa) in all is air passing a shut inlet. The step: 4 x the noise of a reading's
#: difference (300 Pa RMS each, 244 Pa steps: about 0.5 kPa); the count: a sensor fault's jump (its onset, its
#: clearing) is one sample; the total: twice p_abs, above a held platform's settling (a few kPa of volume work). A
#: stuck-open inlet feeding a muscle at 2 bar moves it 10 - 25 kPa a sample.
SHUTOFF_CUT_STEP = 2.0e3
SHUTOFF_CUT_COUNT = 3
SHUTOFF_CUT_RISE = 2.0 * THRESHOLDS["p_abs"]


def shutoff_stroke_samples(si: dict) -> int:
    """Samples the supply shut-off valve takes to move (DET_CUT_STROKE): its response time (95 % of the stroke) in
    samples, rounded up. From the hold's first sample (the cut commanded) the line behind a venting valve is vented
    this many samples later: a reading that falls from then on is a muscle emptying into the line."""
    return math.ceil(si["shutoff"]["response_time"] / si["control"]["sample_time"] - 1e-9)


def shutoff_open_samples(si: dict) -> int:
    """Samples before a hold's end at which the supply shut-off valve reopens (DET_CUT_OPEN): its stroke, the
    loop's one sample of delay and one more, so that the line is at the supply pressure when the law resumes."""
    return shutoff_stroke_samples(si) + 2


def return_ramp_samples(si: dict) -> int:
    """Samples over which a returning reference's rate limit grows from 0 to limits.reference_rate_max
    (DET_RETURN_RAMP, THRESHOLDS["return_ramp_s"]): a return (after a reference step, a hold, a wait at the posture, a
    rejected burst) starts from rest, so that the law's transient as it resumes does not ride on a reference already
    moving at the platform's rate limit."""
    return max(1, int(round(THRESHOLDS["return_ramp_s"] / si["control"]["sample_time"])))


def tau_abs(si: dict) -> float:
    """The torque residual's threshold, N m: muscle friction and hysteresis breaking away hold the
    platform while the torque builds up, the very signature of a frozen sensor, so the band is the
    config's declared bound of that fast disturbance (robust.d_p_max) unless THRESHOLDS sets one."""
    v = THRESHOLDS["tau_abs"]
    return float(v if v is not None else max(si["design"]["d_p_max"]))


def _exponent_spread(si: dict, keys=("lambda_a", "lambda_b")) -> float:
    """d_lambda = max |bounds.k - nominal.k| / nominal.k over the polytropic exponents ``keys``."""
    return max(max(abs(b - si["nominal"][k]) for b in si["bounds"][k]) / si["nominal"][k] for k in keys)


def p_rel(si: dict) -> float:
    """The pressure residual's relative band, from the declared uncertainty of Eq. 4's prediction (unless
    THRESHOLDS sets one): the prediction Ts p' = Ts (lambda_b R T q - lambda_a p V') / V is off by at most the
    product of the polytropic exponents' spread, d_lambda = max |bounds.lambda_* - nominal.lambda_*| /
    nominal.lambda_*, and the valve's timing (the flow of a pulse starts and ends within valve.opening_time of
    the command, a share d_t = opening_time * pwm_frequency of the period): p_rel = (1 + d_lambda)(1 + d_t) - 1."""
    v = THRESHOLDS["p_rel"]
    if v is not None:
        return float(v)
    d_lam = _exponent_spread(si)
    d_t = si["valve"]["opening_time"] * si["valve"]["pwm_frequency"]
    return exact.f((1 + exact.mpf(d_lam)) * (1 + exact.mpf(d_t)) - 1)


def _velocity_error(si: dict, omega) -> exact.MP.mpf:
    """d_v = |1 - H(j omega)|: the relative error of Eq. 26's velocity estimate (triple pole at w, continuous form
    x_e2 / theta_dot = H = (3 w^2 s + w^3) / (s + w)^3) at omega (rad/s), w the slower of the laws' observers
    (observer.bandwidth, pid.observer_bandwidth)."""
    w = exact.mpf(min(si["observer"]["bandwidth"], si["pid"].get("observer_bandwidth", si["observer"]["bandwidth"])))
    s = exact.MP.mpc(0, omega)
    return abs(1 - (3 * w * w * s + w**3) / (s + w) ** 3)


def _work_band(si: dict, omega) -> float:
    """(1 + d_lambda)(1 + d_v(omega)) - 1: the volume work's band where the observer's velocity is off by d_v."""
    d_lam = _exponent_spread(si, ("lambda_a",))
    return exact.f((1 + exact.mpf(d_lam)) * (1 + _velocity_error(si, omega)) - 1)


def p_work(si: dict) -> float:
    """The band of the volume work's part of the prediction in full motion: lambda_a p V' / V with V' = dV/dx_m J_p
    theta_dot from the observer's velocity, off by d_v = |1 - H(j 2 pi f)| at the envelope's highest frequency f;
    with the exponents' spread, (1 + d_lambda)(1 + d_v) - 1. Kept apart from p_rel: where the platform does not move
    (a frozen transducer, a muscle that gets no air while the reference moves) the work is 0 and the band stays
    p_rel's."""
    return _work_band(si, 2 * exact.MP.pi * exact.mpf(si["envelope"]["frequency_range_hz"][1]))


def p_work_quiet(si: dict) -> float:
    """The work band in quiet motion (the reference's summed |acceleration| at MOTION["quiet_acc"] a_q, where the
    torque band's motion part is 0): (1 + d_lambda)(1 + d_v(omega_q)) - 1, omega_q = sqrt(a_q / sum_j |A_j|) the
    frequency at which a sine of the envelope's amplitude A accelerates at a_q. Between the quiet and the full motion
    the controller interpolates on the torque band's motion part E, p_w = p_work_quiet + (p_work - p_work_quiet) E /
    DET_MOTION (the E of this sample, det_p_work_gain): a sine's d_v ~ 3 omega^2 / w^2 =
    3 a / (sum |A| w^2) is linear in its acceleration a, and the line from d_v(omega_q) to d_v(2 pi f_max), reached
    where E saturates, lies above it; slower-than-envelope references at the same acceleration are smaller in
    amplitude, their work in the absolute band."""
    amp = sum(abs(a) for a in si["envelope"]["amplitude_deg"]) * exact.MP.pi / 180
    return _work_band(si, exact.MP.sqrt(exact.mpf(MOTION["quiet_acc"]) / amp))


#: the torque band's motion part (motion_band): values the controller config does not declare, engineering estimates
MOTION = {
    "friction_speed": 5.0e-3,  # m/s, muscle speed over which the DMSP-20 friction flips (its tanh regularisation), E
    "quiet_acc": 0.03,  # rad/s^2, the quiet motion: summed |reference acceleration| (the fault runs' sine: 0.017), E
}


def motion_band(si: dict, m: dict) -> dict:
    """Coefficients of the torque band's motion part, one band for every task channel, on the law's
    reference's acceleration summed over the channels, a = sum_j |yd2_j| (bounded by
    limits.reference_accel_max; the resume offset after a hold included; a sensor fault does not move it):

        band = d_p + E,  E = max(M sat((a - a_q) / a_f), (1 - Ts / tau_b) E),  M = d_p + D_f,  a_f = 2 v_theta / tau_b

    M: friction + hysteresis (+-d_p) reversing, plus the force-model error D_f = max|bounds.task_disturbance|
    - d_p (a function of the posture) swept, faster than the baseline follows; a_f: the acceleration at
    which a channel's friction reverses within the baseline's time constant tau_b (v_theta = v_s / max_i
    |J_ij|, the channel speed over which a muscle's friction flips); sat clips to [0, 1]. a_q: the quiet
    motion (MOTION), below which the band is d_p alone, so that a slow reference keeps the fault-free
    detector's sensitivity (an angle drift, a frozen angle). One term on one signal, for the firmware's
    instruction budget: the rate (the force model swept at speed) and the viscous, inertia and observer-lag
    parts (linear in the rate, acceleration, jerk) are left out; on the envelope runs (every motion there
    accelerates) they stay inside the margin the saturated band leaves. E decays with the baseline's own
    time constant: a model error that changed at time s is still in the residual as exp(-(t - s) / tau_b)."""
    tb = THRESHOLDS["tau_base_s"]
    nq = si["derived"]["n_q"]
    Jp = m["J_p"]
    jmax = max(abs(Jp[i][j]) for i in range(3) for j in range(nq))
    v_theta = MOTION["friction_speed"] / jmax
    dp = tau_abs(si)
    d_f = max(0.0, max(abs(x) for x in si["bounds"]["task_disturbance"]) - dp)
    a_f = 2.0 * v_theta / tb
    return {
        "det_acc_quiet": MOTION["quiet_acc"],
        "det_acc_full": a_f,
        "det_motion": dp + d_f,
        "det_motion_gain": (dp + d_f) / a_f,
    }


def context(si: dict) -> dict:
    """Template values: the thresholds and the model at the home posture (theta = 0)."""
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
        "det_p_rel": p_rel(si),
        "det_tau_abs": tau_abs(si),
        "det_tau_count": int(t["tau_count"]),
        **motion_band(si, m),
        "det_p_work_quiet": p_work_quiet(si),
        "det_p_work_gain": (p_work(si) - p_work_quiet(si)) / motion_band(si, m)["det_motion"],
        "det_tau_beta": Ts / t["tau_base_s"],
        "det_hold_clear": int(t["hold_clear"]),
        "det_arm": int(round(t["arm_s"] / Ts)),
        # a reference step beyond this in one sample is smoothed: twice the largest step of a reference
        # moving at limits.reference_rate_max (the commanded reference and the return each moving at it)
        "det_jump": 2.0 * si["limits"]["reference_rate_max"] * Ts,
        "det_resume_tau": t["resume_tau_s"],
        "det_resume_ramp": max(1, int(round(t["resume_ramp_s"] / Ts))),
        "det_resume_decay": exact.exp(-Ts / t["resume_tau_s"]),
        "det_return_ramp": return_ramp_samples(si),
        "det_return_rate_step": exact.f(exact.mpf(si["limits"]["reference_rate_max"]) / return_ramp_samples(si)),
        # Eq. 2 and the volume, the model's (docs/model.md): F = p (a (1 - k eps)^2 - b) + c0 + c1 eps + c2 eps^2,
        # V = vk (1 - eps) (1 - (1 - eps)^2 cos^2 a0) + V_dead with vk = pi r0^2 L0 / sin^2 a0
        "det_vk": vk,
        "det_flow": Ts * si["nominal"]["lambda_b"] * si["air"]["gas_constant"] * si["air"]["temperature"],
        "det_work": Ts * si["nominal"]["lambda_a"] * vk,
        "det_cos2": cos2,
        "det_vdead": si["muscle"]["dead_volume"],
        "det_patm": si["air"]["atmospheric_pressure"],
    }


# ---------------------------------------------------------------------------------------------------------------------
# The posture predicted from the measured pressures (issue 20 item 3): Eq. 1 over one sample, against the angle reading

#: the angle sensor, which the controller config does not declare: engineering estimates (configs/plant.toml [sensors],
#: [montecarlo]; /work/shared/rig-data.md)
SENSOR = {
    "angle_resolution_deg": 0.0055,  # deg, one count of a 16-bit absolute encoder over 360 deg, E
    "angle_noise_deg": 0.006,  # deg RMS, the most the rig's encoder is taken to show (plant.toml's draws 0.001-0.006)
    "noise_sigmas": 6.0,  # -, the noise's bound in standard deviations (P = 2e-9 a sample and channel)
}


def _ic0_inverse_columns(si: dict) -> list:
    """The columns of I_c0^-1 (I_c0 the task inertia of Eq. 1 at the home posture, as the torque residual uses it):
    cols[j][i] = (I_c0^-1)_ij, exact."""
    m = model_at(si).home()
    nq = si["derived"]["n_q"]
    return [
        exact.solve([row[:nq] for row in m["I_p"][:nq]], [1.0 if i == j else 0.0 for i in range(nq)]) for j in range(nq)
    ]


def predictor_accel_gain(si: dict) -> float:
    """||I_c0^-1||_inf, 1/(kg m^2): the acceleration error per N m of torque error, the largest over the task
    channels."""
    cols = _ic0_inverse_columns(si)
    nq = len(cols)
    return max(sum(abs(cols[j][i]) for j in range(nq)) for i in range(nq))


def predictor_reading_band(si: dict) -> float:
    """rad, the readings' part of the predictor's band: the prediction of y_k is 2 y_(k-1) - y_(k-2) + Ts^2 a^, a
    (1, -2, 1) combination of three readings, so a constant offset cancels, each reading's rounding (half a count)
    adds up to 2 counts and the noise (independent samples) to sqrt(6) sigma, taken at SENSOR's noise_sigmas."""
    q = exact.mpf(SENSOR["angle_resolution_deg"]) * exact.MP.pi / 180
    s = exact.mpf(SENSOR["angle_noise_deg"]) * exact.MP.pi / 180
    return exact.f(2 * q + exact.mpf(SENSOR["noise_sigmas"]) * exact.MP.sqrt(6) * s)


def predictor_band(si: dict, torque_band: float) -> float:
    """rad, the band of |y_k - prediction| with the torque residual's band ``torque_band`` (N m, DET_TAU_ABS + E):
    Ts^2 ||I_c0^-1|| torque_band + the readings' part. Why the torque band: Eq. 1 gives the acceleration from the
    measured pressures' torque x3 less the viscous torque c_s0 theta_dot^ and the disturbance's slow part (the torque
    residual's baseline); what it leaves out, the fast disturbance (friction and hysteresis reversing, d_p_max) and the
    model errors that pass the baseline at speed (E), is what the torque band declares, over the two samples of the
    second difference (whose kernel, the triangle of width 2 Ts, integrates to Ts^2)."""
    Ts = si["control"]["sample_time"]
    return Ts * Ts * predictor_accel_gain(si) * torque_band + predictor_reading_band(si)


def frozen_min_speed(si: dict, torque_band: float | None = None) -> float:
    """rad/s, the physics limit: the platform's speed (or an angle's drift rate against it) above which a frozen
    (drifting) reading parts from the prediction beyond the band at the first sample after the fault, v_min = band / Ts
    (a frozen reading's second difference is -v Ts: its last step undone). Below it the reading is one the declared
    plant can produce: a platform of inertia I_c0 stopped within one sample by the declared friction d_p_max (or, with a
    longer horizon n Ts, the model's part grows as n^2 and the reading's as n: n = 1 is the best for
    Ts^2 ||I_c0^-1|| d_p >= reading band / n^2). ``torque_band``: DET_TAU_ABS (quiet motion) unless given."""
    tb = tau_abs(si) if torque_band is None else torque_band
    return predictor_band(si, tb) / si["control"]["sample_time"]


def predictor_context(si: dict) -> dict:
    """Template values of the posture predictor (templates/src/pmpm_controller.c.j2, `predict_posture`)."""
    nq = si["derived"]["n_q"]
    Ts2 = exact.mpf(si["control"]["sample_time"]) ** 2
    cols = _ic0_inverse_columns(si)
    big = max(abs(x) for c in cols for x in c)
    cols = [[0.0 if abs(x) < 1e-9 * big else x for x in c] for c in cols]  # round-off of the largest: exactly 0
    return {
        # row-major Ts^2 I_c0^-1: [i][j] = Ts^2 (I_c0^-1)_ij = Ts^2 cols[j][i]
        "det_pred_m": [exact.f(Ts2 * exact.mpf(cols[j][i])) for i in range(nq) for j in range(nq)],
        "det_pred_gain": exact.f(Ts2 * exact.mpf(predictor_accel_gain(si))),
        "det_pred_reading": predictor_reading_band(si),
    }
