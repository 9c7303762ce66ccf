"""MAVLink link: sans-I/O mission protocol, codec, mock autopilots, uploader, verifier.

Importing this package selects MAVLink 2 for pymavlink (``MAVLINK20=1``, gotcha 14) before any
submodule imports ``pymavlink.mavutil``, which reads it at import time.
"""

from __future__ import annotations

import os

os.environ["MAVLINK20"] = "1"

__all__: list[str] = []
