"""Byte transports and the host's session with a board.

A transport moves bytes: :class:`TcpTransport` (QEMU's serial on a socket: ``-serial tcp:HOST:PORT``,
the host listening) and :class:`SerialTransport` (a real board on a serial port through pyserial).
:class:`Session` speaks the protocol over either: HELLO handshake (checks the protocol version, n_q
and the config sha256 of the firmware against the host's generated code), one SENSORS -> COMMAND
exchange per sample with a reply timeout and retries (a repeated sample is answered by the board
without a second controller step), STOP. Every rejected or unexpected frame counts as a link error;
a sample that gets no valid answer after ``retries`` tries raises :class:`LinkError` (naming a board that
restarted inside the session, e.g. by its watchdog: it answers as if there had been no HELLO).
"""

from __future__ import annotations

import socket
import time

from . import params as PB
from . import protocol as P


class LinkError(RuntimeError):
    """The board did not answer (or answered nonsense) within the retries; one line."""


class TcpTransport:
    """A TCP connection; ``listen()`` then ``accept()`` for QEMU connecting as a client."""

    def __init__(self, sock: socket.socket):
        self.sock = sock
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

    @staticmethod
    def listen(host: str = "127.0.0.1") -> socket.socket:
        srv = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        srv.bind((host, 0))
        srv.listen(1)
        return srv

    @classmethod
    def accept(cls, srv: socket.socket, timeout: float, alive=lambda: True) -> TcpTransport:
        t_end = time.monotonic() + timeout
        srv.settimeout(0.1)
        while True:
            try:
                conn, _ = srv.accept()
                return cls(conn)
            except TimeoutError:
                if time.monotonic() > t_end or not alive():
                    raise LinkError(f"no connection on port {srv.getsockname()[1]} within {timeout:g} s") from None

    @classmethod
    def connect(cls, host: str, port: int, timeout: float = 5.0) -> TcpTransport:
        return cls(socket.create_connection((host, port), timeout=timeout))

    def write(self, data: bytes) -> None:
        self.sock.sendall(data)

    def read(self, timeout: float) -> bytes:
        """Whatever arrives within timeout (b"" if nothing)."""
        self.sock.settimeout(max(timeout, 1e-4))
        try:
            data = self.sock.recv(4096)
        except TimeoutError:
            return b""
        if not data:
            raise LinkError("the board closed the connection")
        return data

    def close(self) -> None:
        self.sock.close()


class SerialTransport:
    """A serial port (pyserial): 8N1, no flow control, at ``baud`` (the firmware's PMPM_STM32_BAUD)."""

    def __init__(self, port: str, baud: int = 921600):
        try:
            import serial
        except ImportError:  # pragma: no cover - pyserial is a dependency
            raise LinkError("pyserial is not installed: pip install pyserial") from None
        try:
            self.ser = serial.Serial(
                port, baudrate=baud, bytesize=8, parity="N", stopbits=1, timeout=0, xonxoff=False, rtscts=False
            )
        except (serial.SerialException, ValueError) as e:
            raise LinkError(f"cannot open serial port {port}: {e}") from None
        self.ser.reset_input_buffer()

    def write(self, data: bytes) -> None:
        self.ser.write(data)
        self.ser.flush()

    def read(self, timeout: float) -> bytes:
        self.ser.timeout = max(timeout, 1e-4)
        first = self.ser.read(1)
        return first + self.ser.read(self.ser.in_waiting) if first else b""

    def close(self) -> None:
        self.ser.close()


class Session:
    """The host's side of the protocol over a transport."""

    def __init__(self, transport, n_q: int, timeout: float = 0.5, retries: int = 3):
        self.t = transport
        self.n_q = n_q
        self.timeout = timeout
        self.retries = retries
        self.seq = 0
        self.dec = P.StreamDecoder()
        self.pending: list[bytes] = []
        self.link_errors = 0  # frames rejected on the host, ERROR replies, timeouts, stale replies
        self.events: list[str] = []
        self.hello_reply: P.HelloReply | None = None
        self.in_session = False  # a HELLO was answered and no STOP since: the board must know the session
        self.board_restarted = False  # in the session the board answered as if it had not had the HELLO

    def _next_seq(self) -> int:
        self.seq = (self.seq + 1) & 0xFFFF
        return self.seq

    def _error(self, what: str) -> None:
        self.link_errors += 1
        if len(self.events) < 50:
            self.events.append(what)

    def _await(self, seq: int, want: int, timeout: float):
        """The reply of type ``want`` to ``seq`` within timeout; None on timeout or after an ERROR for it."""
        t_end = time.monotonic() + timeout
        while True:
            while self.pending:
                raw = self.pending.pop(0)
                try:
                    typ, s, body = P.unframe(raw)
                    msg = P.decode(typ, body, self.n_q)
                except P.FrameError as e:
                    self._error(f"host rejected a frame: {e}")
                    continue
                if typ == P.ERROR:
                    self._error(f"board ERROR: {msg['reason']} (type 0x{msg['type']:02x}, seq {msg['seq']})")
                    self.board_restarted |= msg["code"] == P.E_NOT_RUNNING and self.in_session
                    if s == seq or msg["seq"] == 0xFFFF:
                        return None  # retry now
                    continue
                if s != seq or typ != want:
                    self._error(f"stale or unexpected {P.TYPE_NAMES.get(typ, hex(typ))} seq {s} (waiting for {seq})")
                    continue
                return msg
            left = t_end - time.monotonic()
            if left <= 0:
                return None
            self.pending += self.dec.feed(self.t.read(left))

    def request(self, make, want: int, what: str, timeout: float | None = None, retries: int | None = None):
        """Send make(seq) and wait for the reply; retry with the same sequence number; LinkError after the last try."""
        seq = self._next_seq()
        tries = self.retries if retries is None else retries
        timeout = self.timeout if timeout is None else timeout
        for attempt in range(tries):
            self.t.write(make(seq))
            msg = self._await(seq, want, timeout)
            if msg is not None:
                return msg
            self._error(f"{what}: no valid reply within {timeout:g} s (try {attempt + 1} of {tries})")
        if self.board_restarted:
            raise LinkError(
                f"{what}: the board restarted since HELLO and lost the session (a watchdog reset? a new HELLO"
                " reports the cause)"
            )
        raise LinkError(
            f"{what}: no valid reply from the board after {tries} tries of {timeout:g} s"
            f" ({self.events[-1] if self.events else 'nothing received'})"
        )

    def hello(
        self,
        mode: int,
        board_timeout_ms: int = 0,
        expect_sha: str | None = None,
        timeout: float = 0.2,
        retries: int = 50,
    ) -> P.HelloReply:
        """The handshake (retried: a board still booting drops bytes); checks n_q and the config sha256."""
        r = self.request(
            lambda s: P.hello(s, mode, self.n_q, board_timeout_ms), P.HELLO_REPLY, "HELLO", timeout, retries
        )
        if r.n_q != self.n_q:
            raise LinkError(f"the firmware controls {r.n_q} axes, the host {self.n_q}")
        if expect_sha is not None and not expect_sha.startswith(r.config_sha):
            raise LinkError(
                f"the firmware was generated from config {r.config_sha}, the host from {expect_sha[:16]}:"
                " rebuild the firmware from the same generated folder"
            )
        self.hello_reply = r
        self.in_session, self.board_restarted = True, False
        self.link_errors = 0  # the boot's dropped HELLOs are not link errors
        self.events.clear()
        return r

    def step(self, sample: int, theta, p, ref) -> P.Command:
        cmd = self.request(lambda s: P.sensors(s, sample, theta, p, ref), P.COMMAND, f"sample {sample}")
        if cmd.sample != sample:
            raise LinkError(f"sample {sample}: the board answered for sample {cmd.sample}")
        return cmd

    def stop(self) -> dict:
        r = self.request(P.stop, P.STOP_REPLY, "STOP")
        self.in_session = False
        return r

    def rearm(self) -> bool:
        """The operator's re-arm between two samples, once the fault is mended: True when it ended a latched hold (the
        board's status said PMPM_STATUS_HOLD_LATCHED; the law resumes as after a hold, and the next COMMAND's link
        status has ST_REARMED), False when nothing was latched (nothing changed; also the answer to a retry after a
        lost REARM_REPLY, whose first try ended the latch: the next COMMAND tells)."""
        return self.request(P.rearm, P.REARM_REPLY, "REARM")["result"] == 1

    def params(self, block: bytes) -> dict:
        """Send a runtime parameter block between two samples: {"result": 0 (applied) or P.PARAMS_REJECTED,
        "applied": blocks applied since HELLO}. The block goes in pieces (P.pieces), each answered before the
        next: PIECE_REPLY with the bytes received so far, the last PARAMS_REPLY. After a piece without a valid
        answer the whole block is sent again from offset 0 (the board drops a partial block at any other
        frame, so a retry after a lost PARAMS_REPLY applies the same block again); LinkError after the last try.
        A block of this host's layout goes in the board's (HELLO_REPLY params_bytes: PB.for_board, e.g. without the
        multisine's sines on the STM32F4 link image); LinkError when it does not fit it."""
        if self.hello_reply is not None and self.hello_reply.params_bytes:
            try:
                block = PB.for_board(block, self.hello_reply.params_bytes)
            except ValueError as e:
                raise LinkError(f"PARAMS: {e}") from None
        parts = P.pieces(block, self.n_q)
        for attempt in range(self.retries):
            for i, (offset, data) in enumerate(parts):
                last = i == len(parts) - 1
                seq = self._next_seq()
                self.t.write(P.params(seq, offset, data))
                msg = self._await(seq, P.PARAMS_REPLY if last else P.PIECE_REPLY, self.timeout)
                if msg is None:
                    self._error(f"PARAMS piece at {offset}: no valid reply within {self.timeout:g} s")
                    break
                if last:
                    return msg
                if msg["received"] != offset + len(data) or msg["size"] != len(block):
                    self._error(f"PARAMS piece at {offset}: the board has {msg['received']} of {msg['size']} bytes")
                    break
            self._error(f"PARAMS: try {attempt + 1} of {self.retries} failed, the block is sent again")
        if self.board_restarted:
            raise LinkError("PARAMS: the board restarted since HELLO and lost the session (a watchdog reset?)")
        raise LinkError(
            f"PARAMS: no valid reply from the board after {self.retries} tries"
            f" ({self.events[-1] if self.events else 'nothing received'})"
        )
