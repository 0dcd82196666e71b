"""A board on the serial link: the STM32F4 image under QEMU netduinoplus2 (started here, its USART1 on a local
TCP socket) or a real board on a serial port. Used by the processor-in-the-loop run (link/pil.py) and the
firmware's replay over the link (firmware/qemu.py)."""

from __future__ import annotations

import subprocess
from pathlib import Path

from .transport import LinkError, SerialTransport, TcpTransport

#: the board's link timeout asked for under QEMU, ms of the board's clock (see docs/user-guide/pil.md)
QEMU_BOARD_TIMEOUT_MS = 2000


def qemu_command(elf: Path, port: int, machine: str = "netduinoplus2", extra: list[str] | None = None) -> list[str]:
    """The emulated board, its USART1 on the host's socket at ``port``; ``extra``: more QEMU options (e.g. ``-d
    unimp -D FILE``: the accesses to the devices QEMU does not model, such as the IWDG and the RCC, logged)."""
    return [
        "qemu-system-arm",
        "-M",
        machine,
        "-nographic",
        "-monitor",
        "none",
        "-serial",
        f"tcp:127.0.0.1:{port},nodelay=on",
        "-icount",
        "shift=0",
        "-kernel",
        str(elf),
        *(extra or []),
    ]


class Board:
    """A board to talk to: QEMU started here (and stopped at close), or a serial port."""

    def __init__(
        self,
        elf: Path | None,
        port: str | None = None,
        baud: int = 921600,
        machine: str = "netduinoplus2",
        extra: list[str] | None = None,
    ):
        self.proc = None
        self.command = None
        if port:
            self.transport = SerialTransport(port, baud)
            self.name = f"serial {port} @ {baud}"
            return
        srv = TcpTransport.listen()
        self.command = qemu_command(elf, srv.getsockname()[1], machine, extra)
        self.proc = subprocess.Popen(
            self.command, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE
        )
        try:
            self.transport = TcpTransport.accept(srv, 20.0, alive=lambda: self.proc.poll() is None)
        except LinkError as e:
            self.close()
            raise LinkError(f"QEMU did not connect its serial port: {e}; {self.stderr()}") from None
        finally:
            srv.close()
        self.name = machine

    def stderr(self) -> str:
        if self.proc is None or self.proc.poll() is None:
            return ""
        return (self.proc.stderr.read() or b"").decode(errors="replace").strip()[-300:]

    def close(self) -> None:
        tr = getattr(self, "transport", None)
        if tr is not None:
            tr.close()
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
