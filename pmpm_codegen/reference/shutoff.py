"""The oracle of the supply shut-off valve's reaction (config ``[shutoff]``): supply_guard, the cut bit of the safe
command and supply_cut_command of templates/src/pmpm_controller.c.j2, written from docs/design-notes.md ("The supply
shut-off valve"), not from the C.

The guard runs on the samples that hold (the detector's hold: every valve shut) with the conditioned readings p
(clamped to [0, supply]). It keeps, per muscle, the run of held samples in a row whose reading moved by more than
``step`` (rising; or, a venting valve, falling once ``stroke_samples`` held samples passed: the valve's response
time, the line vented from then) and the reading the run
started from; a run of ``count`` samples that moved by more than ``rise`` in all latches the cut. The cut bit: latched,
or holding with fewer than ``hold_clear - open_samples`` clean samples. Latched, the command shuts every inlet; a
venting valve's opens each outlet by ``(p_i - r (p0_i + rise)) / rise`` in [0, 1], r = min(1, min_j p_j / (p0_j +
rise)), p0 the readings when the cut latched (the moving muscle's: where its run started), p as given (every outlet
fully open when a reading is rejected).
"""

from __future__ import annotations

import math

import numpy as np

from ..export.detection import (
    SHUTOFF_CUT_COUNT,
    SHUTOFF_CUT_RISE,
    SHUTOFF_CUT_STEP,
    THRESHOLDS,
    shutoff_open_samples,
    shutoff_stroke_samples,
)


class ReferenceShutoff:
    """The shut-off's state and its three steps; ``si`` a config that declares ``[shutoff]``."""

    def __init__(self, si: dict):
        self.vents = bool(si["shutoff"]["vents"])
        self.open_samples = shutoff_open_samples(si)
        self.stroke_samples = shutoff_stroke_samples(si)
        self.hold_clear = int(THRESHOLDS["hold_clear"])
        self.step_pa, self.count, self.rise = SHUTOFF_CUT_STEP, SHUTOFF_CUT_COUNT, SHUTOFF_CUT_RISE
        self.reset()

    def reset(self):
        """pmpm_ctrl_init (and pmpm_ctrl_rearm): open, nothing seen."""
        self.cut = False
        self.n = 0  # held samples of this hold seen
        self.run = np.zeros(3, int)
        self.p0 = np.zeros(3)
        self.prev = np.zeros(3)

    def not_holding(self):
        """A sample that ran the law: the next hold's test starts afresh."""
        self.n = 0

    def guard(self, p):
        """One held sample with the conditioned readings ``p``."""
        p = np.asarray(p, float)
        for i in range(3):
            d = p[i] - self.prev[i]
            r = int(self.run[i])
            if self.n == 0:
                r = 0
            elif d > self.step_pa:
                r = r + 1 if r > 0 else 1
            elif self.vents and d < -self.step_pa and self.n > self.stroke_samples:
                r = r - 1 if r < 0 else -1
            else:
                r = 0
            if r == 0:
                self.p0[i] = p[i]
            elif abs(r) == 1:
                self.p0[i] = self.prev[i]
            if abs(r) >= self.count and abs(p[i] - self.p0[i]) > self.rise:
                self.cut = True
            self.run[i] = max(-self.count, min(self.count, r))
            self.prev[i] = p[i]
        self.n = min(self.n + 1, self.open_samples + 1)

    def cut_bit(self, holding: bool, hold_clear: int) -> bool:
        """Whether the valve is commanded shut on a sample of the safe command."""
        return self.cut or (holding and hold_clear + self.open_samples < self.hold_clear)

    def command(self, p_raw, rejected: bool) -> np.ndarray:
        """The latched cut's duties (inlet[3], outlet[3]) for the raw readings ``p_raw``."""
        duty = np.zeros(6)
        if not self.vents:
            return duty
        p_raw = np.asarray(p_raw, float)
        top = self.p0 + self.rise
        ratio = 1.0
        for i in range(3):
            f = p_raw[i] / top[i]
            if f < ratio:  # a NaN fails the comparison, as in the C
                ratio = f
        for i in range(3):
            e = (p_raw[i] - ratio * top[i]) * (1.0 / self.rise)  # the C's DET_CUT_VENT_GAIN
            duty[3 + i] = 1.0 if rejected else (min(e, 1.0) if e > 0.0 and not math.isnan(e) else 0.0)
        return duty
