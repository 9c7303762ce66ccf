"""The only socket code of the mock vehicles: non-blocking UDP and a select wait.

Loopback by default; every endpoint is bound explicitly (port 0 = a free port chosen by the
OS). The GCS side does not use this module: it talks through pymavlink's ``mavutil``
connections, which is what makes it work against real SITL and serial links.
"""

from __future__ import annotations

import contextlib
import errno
import select
import socket

__all__ = ["UdpSocket", "wait_readable", "Address"]

Address = tuple[str, int]
_MAX_DATAGRAM = 65535


class UdpSocket:
    """A bound, non-blocking UDP socket."""

    def __init__(self, host: str = "127.0.0.1", port: int = 0) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setblocking(False)
        try:
            self.sock.bind((host, port))
        except OSError:
            self.sock.close()
            raise
        self.host = host
        self.port = int(self.sock.getsockname()[1])

    def fileno(self) -> int:
        return self.sock.fileno()

    def recv_all(self) -> list[tuple[bytes, Address]]:
        """Every datagram waiting now (possibly none)."""
        out: list[tuple[bytes, Address]] = []
        while True:
            try:
                data, addr = self.sock.recvfrom(_MAX_DATAGRAM)
            except BlockingIOError:
                return out
            except OSError as exc:  # ICMP port unreachable from an earlier send
                if exc.errno in (errno.ECONNREFUSED, errno.ECONNRESET):
                    continue
                raise
            out.append((data, (addr[0], int(addr[1]))))

    def sendto(self, data: bytes, addr: Address) -> None:
        """Send one datagram; a full buffer or an unreachable peer drops it (it's UDP)."""
        with contextlib.suppress(BlockingIOError, ConnectionRefusedError, OSError):
            self.sock.sendto(data, addr)

    def close(self) -> None:
        self.sock.close()


def wait_readable(socks: list[UdpSocket], timeout: float | None) -> list[UdpSocket]:
    """``select`` on ``socks`` for at most ``timeout`` seconds (``None`` = forever)."""
    if not socks:
        return []
    t = None if timeout is None else max(0.0, timeout)
    try:
        ready, _, _ = select.select(socks, [], [], t)
    except (OSError, ValueError):  # a socket was closed under us during shutdown
        return []
    return list(ready)
