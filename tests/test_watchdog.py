"""The STM32F4 image's watchdog (firmware/pmpm_watchdog.c, driven by firmware/stm32f4/hal_stm32f4.c), on the host.

QEMU 7.2's netduinoplus2 does not model the IWDG (nor the RCC: RCC_CSR reads 0), so the watchdog never bites
there; its rule is tested here, the generated C built with cc under the strict warning set and driven by
pmpm_codegen/csrc/watchdog_host.c:
- the timeout arithmetic against RM0090's formula t = (4 << PR) (RLR + 1) / f_LSI: never shorter than asked at
  the fastest LSI, one count less would be, the smallest prescaler; the longest link timeout the IWDG outlasts;
- the reset cause of every combination of RCC_CSR's seven flags against the priority stated in pmpm_watchdog.c,
  and the flags of the real resets (RM0090's reset value after power-on, a watchdog reset with its NRST pulse);
- the feed rule in virtual time, against this file's own model of the IWDG (a counter reloaded by a feed,
  biting when it runs out) and of the HAL's wait loop: sessions, host pauses, STOP and a board never used cause
  no reset at the fastest LSI; a firmware hung with a valve open, or a wait loop that keeps polling without
  its link timeout closing the valves, is reset within the timeout at every LSI frequency.
Under QEMU (tests/test_pil.py) the image reports the reset cause "unknown" and writes the IWDG's registers in
the order here.
"""

from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

import pytest

from pmpm_codegen.link import protocol as P

from .conftest import GENERATED
from .test_hardening import STRICT

ROOT = Path(__file__).resolve().parent.parent
FW = GENERATED / "firmware"

# the constants of pmpm_watchdog.h, restated (RM0090 19.4, the STM32F405 datasheet's LSI range)
NONE, START, PROGRAM, FEED, SAFE_STEP = 0, 1, 2, 4, 8
LSI_MIN, LSI_TYP, LSI_MAX = 17_000, 32_000, 47_000
MARGIN_SAMPLES = 4
#: RCC_CSR flags, bit -> the cause it names, most specific first (pmpm_watchdog.c's order); PIN comes with any
#: reset that pulses NRST, so it names the cause only alone
CSR_PRIORITY = [(29, "watchdog"), (30, "window watchdog"), (31, "low-power"), (28, "software"), (27, "power-on")]
CSR_PRIORITY += [(25, "brown-out"), (26, "pin")]


def iwdg_ms(pr: int, rlr: int, lsi_hz: float) -> float:
    """RM0090: the IWDG's timeout, ms."""
    return 1e3 * (4 << pr) * (rlr + 1) / lsi_hz


class WdgHost:
    """watchdog_host.c as a coprocess: one request line, one reply line."""

    def __init__(self, exe: Path):
        self.p = subprocess.Popen([str(exe)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)

    def ask(self, line: str) -> list[int]:
        self.p.stdin.write(line + "\n")
        self.p.stdin.flush()
        out = self.p.stdout.readline().split()
        assert out and out[0] != "?", line
        return [int(x) for x in out] if out[0] != "ok" else []

    def close(self):
        self.p.stdin.close()
        self.p.wait(5)


@pytest.fixture(scope="module")
def wdg(tmp_path_factory):
    exe = tmp_path_factory.mktemp("wdg") / "watchdog_host"
    cmd = ["cc", *STRICT, "-O2", f"-I{FW}", str(ROOT / "pmpm_codegen" / "csrc" / "watchdog_host.c")]
    proc = subprocess.run([*cmd, str(FW / "pmpm_watchdog.c"), "-o", str(exe)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    h = WdgHost(exe)
    yield h
    h.close()


@pytest.fixture(scope="module")
def sample_us():
    si = json.loads((GENERATED / "manifest.json").read_text())["config"]
    return round(si["control"]["sample_time"] * 1e6)


def test_timeout_is_the_link_timeout_and_a_margin_of_samples(wdg, sample_us):
    for us in (1000, sample_us, 10_000, 2500):
        for link in (1, 20, 50, 250, 2000, 22_290, 65_535):
            assert wdg.ask(f"timeout {link} {us}") == [link + math.ceil(MARGIN_SAMPLES * us / 1000)]


def test_reload_against_rm0090(wdg):
    """For every timeout: at least that long at the given LSI, one count less would not be, and no smaller
    prescaler reaches it; beyond the IWDG's longest, its longest and a refusal."""
    longest = {f: iwdg_ms(6, 4095, f) for f in (LSI_MAX, LSI_TYP)}
    for f in (LSI_MAX, LSI_TYP):
        for t in [1, 2, 7, 50, 70, 87, 100, 349, 512, 1000, 2020, 4096, 8191, 16_000, 22_310, 22_311, 32_767, 65_555]:
            ok, pr, rlr = wdg.ask(f"reload {t} {f}")
            if t > longest[f]:
                assert (ok, pr, rlr) == (0, 6, 4095), t
                continue
            assert ok == 1 and 0 <= pr <= 6 and 0 <= rlr <= 4095, t
            assert iwdg_ms(pr, rlr, f) >= t - 1e-9, (t, pr, rlr)
            assert rlr == 0 or iwdg_ms(pr, rlr - 1, f) < t, (t, pr, rlr)
            assert pr == 0 or iwdg_ms(pr - 1, 4095, f) < t, (t, pr, rlr)
    assert wdg.ask("reload 70 0") == [0, 6, 4095]  # no clock: refused, not a division by zero
    assert wdg.ask(f"reload {2**32 - 1} {LSI_MAX}") == [0, 6, 4095]  # the product beyond 32 bits


def test_the_longest_link_timeout_the_watchdog_outlasts(wdg, sample_us):
    (m,) = wdg.ask(f"max {sample_us}")
    margin = math.ceil(MARGIN_SAMPLES * sample_us / 1000)
    assert m == math.floor(iwdg_ms(6, 4095, LSI_MAX)) - margin  # 22,310 - 20 ms at Ts 5 ms
    assert wdg.ask(f"reload {m + margin} {LSI_MAX}")[0] == 1
    assert wdg.ask(f"reload {m + margin + 1} {LSI_MAX}")[0] == 0


def test_default_session_figures(wdg, sample_us):
    """The figures pmpm_watchdog.h states for the default config (link timeout 50 ms, Ts 5 ms)."""
    assert sample_us == 5000
    wdg.ask(f"init {sample_us} {sample_us}")
    act, t, pr, rlr = wdg.ask("step 50")
    assert act == START | PROGRAM | FEED and (t, pr, rlr) == (70, 0, 822)
    assert iwdg_ms(pr, rlr, LSI_MAX) == pytest.approx(70.04, abs=0.01)
    assert iwdg_ms(pr, rlr, LSI_TYP) == pytest.approx(102.9, abs=0.1)
    assert iwdg_ms(pr, rlr, LSI_MIN) == pytest.approx(193.6, abs=0.1)


def test_reset_cause_of_every_flag_combination(wdg):
    codes = {v: k for k, v in P.RESET_CAUSES.items()}
    for flags in range(128):
        csr = flags << 25
        want = next((name for bit, name in CSR_PRIORITY if csr >> bit & 1), "unknown")
        # RMVF, LSIRDY and LSION do not matter
        for extra in (0, 1 << 24, 0b11):
            assert wdg.ask(f"cause {csr | extra:x}") == [codes[want]], hex(csr | extra)
    # the flags real resets leave (RM0090 7.3.21: after power-on the register reads 0x0E000000)
    named = {0x0E000000: "power-on", 0x24000000: "watchdog", 0x14000000: "software", 0x04000000: "pin"}
    named |= {0x06000000: "brown-out", 0: "unknown"}
    for csr, name in named.items():
        assert P.RESET_CAUSES[wdg.ask(f"cause {csr:x}")[0]] == name


class Rig:
    """The HAL around the rule, in virtual time (1 tick = 1 us): the wait loop polls every ``poll`` us, closes
    every valve at the link timeout since the last frame (``link_timeout_path``: False models a firmware whose
    wait loop still polls but whose timeout path is broken), a control step opens the valves; the IWDG is this
    model's: started, reloaded by a feed, biting when a feed comes later than its timeout at ``lsi`` Hz."""

    def __init__(self, wdg: WdgHost, sample_us: int, lsi: float, link_ms: int = 50, poll: int = 1000):
        self.w, self.lsi, self.link_ms, self.poll = wdg, lsi, link_ms, poll
        self.w.ask(f"init {sample_us} {sample_us}")
        self.t = 0
        self.deadline = None  # us at which the IWDG bites
        self.pr, self.rlr = 0, 4095  # the IWDG's reset values
        self.bite = None
        self.open = False
        self.running = False
        self.last_frame = 0
        self.safe_steps = 0
        self.link_timeout_path = True

    def _do(self, act: int) -> None:
        if act & SAFE_STEP:
            assert not self.open
            self.safe_steps += 1
        if act & START:
            assert self.deadline is None
            self.deadline = self.t + 1e3 * iwdg_ms(self.pr, self.rlr, self.lsi)
        if act & PROGRAM:
            _, _, self.pr, self.rlr = self.programmed
        if act & FEED:
            assert self.deadline is not None
            self.deadline = self.t + 1e3 * iwdg_ms(self.pr, self.rlr, self.lsi)

    def _advance(self, us: int) -> bool:
        self.t += us
        if self.deadline is not None and self.t > self.deadline and self.bite is None:
            self.bite = self.deadline
        return self.bite is not None

    def wait(self, us: int) -> None:
        """The wait loop for ``us`` without a frame."""
        end = self.t + us
        while self.t < end and not self._advance(min(self.poll, end - self.t)):
            if self.running and self.link_timeout_path and self.open and self.t - self.last_frame >= 1e3 * self.link_ms:
                self.open = False  # the link's timeout: every valve closed
                assert self.w.ask("safe") == []
            self._do(self.w.ask(f"idle {self.poll}")[0])

    def hello(self, link_ms: int) -> None:
        self.running, self.link_ms, self.last_frame = True, link_ms, self.t

    def step(self) -> int:
        """A SENSORS frame, the control step (the valves open), its COMMAND sent: what the rule said."""
        self.last_frame = self.t
        self.open = True
        self.programmed = self.w.ask(f"step {self.link_ms}")
        self._do(self.programmed[0])
        return self.programmed[0]

    def stop(self) -> None:
        self.last_frame = self.t
        self.open, self.running = False, False
        assert self.w.ask("safe") == []


@pytest.mark.parametrize("lsi", [LSI_MAX, LSI_MIN])
def test_a_live_firmware_is_never_reset(wdg, sample_us, lsi):
    """At the fastest LSI the timeout is shortest (70 ms): a board never used, sessions, a host that pauses
    past the link timeout, a STOP and a long idle after it: no bite; safe steps once a sample period."""
    r = Rig(wdg, sample_us, lsi)
    r.wait(5_000_000)  # 5 s before any session: the watchdog is not started, nothing to guard
    assert r.deadline is None and r.safe_steps == pytest.approx(1000, abs=1)
    r.hello(50)
    acts = []
    for _ in range(400):  # 2 s of samples
        acts.append(r.step())
        r.wait(sample_us)
    assert acts[0] == START | PROGRAM | FEED and set(acts[1:]) == {FEED}
    before = r.safe_steps
    r.wait(3_000_000)  # the host pauses 3 s: the link timeout closes the valves at 50 ms, safe steps feed
    assert not r.open and r.safe_steps - before == pytest.approx((3_000_000 - 50_000) / sample_us, abs=2)
    r.hello(2000)  # a session with a 2 s link timeout: the next step programs 2,020 ms
    act = r.step()
    assert act == PROGRAM | FEED and r.programmed[1] == 2020
    r.wait(1_900_000)  # a pause shorter than the link timeout: the valves stay open, the watchdog outlasts it
    assert r.open
    r.step()
    r.wait(2_500_000)  # longer: the link timeout closes them at 2 s
    assert not r.open
    r.step()
    r.stop()
    r.wait(10_000_000)  # 10 s after STOP
    assert r.bite is None, f"bitten at {r.bite / 1e6:.4f} s"


@pytest.mark.parametrize("lsi", [LSI_MAX, LSI_TYP, LSI_MIN])
def test_a_hung_firmware_is_reset(wdg, sample_us, lsi):
    """Hung after a control step with the valves open (in the step, a send, the fault handler: nothing calls
    the rule), or a wait loop that polls on but never closes the valves: the watchdog bites, at its timeout
    after the last feed (70 ms at 47 kHz, 194 ms at 17 kHz)."""
    want_ms = iwdg_ms(0, 822, lsi)
    for broken_wait_loop in (False, True):
        r = Rig(wdg, sample_us, lsi)
        r.hello(50)
        for _ in range(10):
            r.step()
            r.wait(sample_us)
        r.step()
        last_feed = r.t
        if broken_wait_loop:
            r.link_timeout_path = False
            r.wait(1_000_000)  # only the idle polls: none of them feeds while a valve is open
        else:
            r._advance(1_000_000)
        assert r.open and r.bite is not None
        assert (r.bite - last_feed) / 1e3 == pytest.approx(want_ms, abs=1e-6)
