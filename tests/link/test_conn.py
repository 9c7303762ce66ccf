"""Connection strings are checked before pymavlink guesses what they mean."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from missionplan.errors import LinkError
from missionplan.link.conn import CONN_FORMS, parse_conn
from missionplan.link.gcs import GcsLink


@pytest.mark.parametrize(
    ("text", "kind", "host", "port"),
    [
        ("udpout:127.0.0.1:14551", "udpout", "127.0.0.1", 14551),
        ("udpin:0.0.0.0:14550", "udpin", "0.0.0.0", 14550),
        ("tcp:localhost:5760", "tcp", "localhost", 5760),
        ("udp:0.0.0.0:14550", "udp", "0.0.0.0", 14550),
        ("tcpin:0.0.0.0:5760", "tcpin", "0.0.0.0", 5760),
    ],
)
def test_network_forms_are_parsed(text, kind, host, port):
    """Each supported network form gives its kind, host and port."""
    c = parse_conn(text)
    assert (c.kind, c.host, c.port, c.text) == (kind, host, port, text)


@pytest.mark.parametrize(
    ("text", "device", "baud"),
    [("/dev/ttyACM0", "/dev/ttyACM0", None), ("/dev/ttyUSB0,57600", "/dev/ttyUSB0", 57600)],
)
def test_serial_forms_are_parsed(text, device, baud):
    """A device without a colon is serial, with an optional positive baud."""
    c = parse_conn(text)
    assert (c.kind, c.device, c.baud) == ("serial", device, baud)


@pytest.mark.parametrize(
    ("text", "why"),
    [
        ("bogus:xx", "unknown kind 'bogus'"),
        ("udpout:127.0.0.1:xx", "port 'xx'"),
        ("udpout:127.0.0.1:70000", "port '70000'"),
        ("udpout:14551", "needs HOST:PORT"),
        ("tcp::5760", "needs HOST:PORT"),
        ("udpout:::1:14551", "IPv6"),
        ("/dev/ttyUSB0,fast", "baud 'fast'"),
        ("", "empty"),
    ],
)
def test_bad_strings_name_the_problem_and_the_forms(text, why):
    """A malformed string says what is wrong and lists every valid form."""
    with pytest.raises(ValueError, match="is not a connection") as info:
        parse_conn(text)
    assert why in str(info.value) and CONN_FORMS in str(info.value)


@given(st.text(alphabet="abcdefxyz:.,/0123456789", max_size=30))
def test_parse_never_raises_anything_but_valueerror(text):
    """Any text either parses to a form whose port/baud is valid, or raises ValueError."""
    try:
        c = parse_conn(text)
    except ValueError:
        return
    if c.kind == "serial":
        assert c.device and ":" not in c.device and (c.baud is None or c.baud > 0)
    else:
        assert c.host and 1 <= (c.port or 0) <= 65535


def test_gcs_link_refuses_a_bad_string_as_a_link_error():
    """GcsLink reports a malformed string as LinkError with the forms, not an int() error."""
    with pytest.raises(LinkError, match="udpout:HOST:PORT"):
        GcsLink("bogus:xx", 1)
