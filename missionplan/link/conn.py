"""Validate a ``--link`` connection string before pymavlink sees it.

pymavlink's ``mavlink_connection`` guesses from the text: ``bogus:xx`` becomes a UDP socket
and fails with Python's ``int()`` message, a typo in ``udpout`` becomes a serial port. So
the CLI checks the forms missionplan supports first and says which ones exist
(:data:`CONN_FORMS`):

* ``udpout:HOST:PORT`` (we send first; the mock, SITL's ``--out``), ``udpin:HOST:PORT``
  (we listen), ``tcp:HOST:PORT`` (we connect: SITL's 5760). pymavlink's aliases
  ``udp:HOST:PORT`` (= ``udpin``) and ``tcpin:HOST:PORT`` (we listen on TCP) are accepted
  too, as users copy them from MAVProxy command lines;
* a serial device without a colon, optionally ``,BAUD``: ``/dev/ttyACM0``,
  ``/dev/ttyUSB0,57600``, ``COM3,115200``.

``HOST`` must be non-empty (an IPv4 address or a name; pymavlink cannot take IPv6 here),
``PORT`` 1-65535, ``BAUD`` a positive integer. Pure: no sockets are opened.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Conn", "parse_conn", "CONN_FORMS"]

#: Shown in every refusal.
CONN_FORMS = (
    "udpout:HOST:PORT, udpin:HOST:PORT, tcp:HOST:PORT, "
    "or a serial device[,BAUD] such as /dev/ttyACM0,57600 or COM3"
)
_NET_KINDS = ("udpout", "udpin", "udp", "tcp", "tcpin")


@dataclass(frozen=True, slots=True)
class Conn:
    """A checked connection: ``kind`` is a network prefix or ``"serial"``."""

    kind: str
    text: str
    host: str | None = None
    port: int | None = None
    device: str | None = None
    baud: int | None = None


def _bad(text: str, why: str) -> ValueError:
    return ValueError(f"{text!r} is not a connection ({why}); use {CONN_FORMS}")


def _port(text: str, value: str) -> int:
    if not value.isdigit() or not 1 <= int(value) <= 65535:
        raise _bad(text, f"port {value!r} is not a number from 1 to 65535")
    return int(value)


def parse_conn(text: str) -> Conn:
    """Check ``text`` against the supported forms; raise :class:`ValueError` naming them."""
    s = text.strip()
    if not s:
        raise _bad(text, "empty")
    if ":" in s:
        kind, _, rest = s.partition(":")
        if kind not in _NET_KINDS:
            raise _bad(text, f"unknown kind {kind!r}")
        host, sep, port = rest.rpartition(":")
        if not sep or not host:
            raise _bad(text, f"{kind} needs HOST:PORT")
        if ":" in host:
            raise _bad(text, "IPv6 hosts are not supported; use an IPv4 address or a name")
        return Conn(kind, s, host=host, port=_port(text, port))
    device, sep, baud = s.partition(",")
    if not device:
        raise _bad(text, "no serial device")
    if sep and not (baud.isdigit() and int(baud) > 0):
        raise _bad(text, f"baud {baud!r} is not a positive number")
    return Conn("serial", s, device=device, baud=int(baud) if sep else None)
