"""Peeks into CDR-serialised ROS 2 messages without deserialising them."""
from __future__ import annotations

import struct

# Encapsulation identifiers (first two bytes) of plain CDR, big and little endian.
_PLAIN_CDR = {b"\x00\x00": ">", b"\x00\x01": "<"}


def header_stamp_ns(data: bytes) -> int | None:
    """``header.stamp`` [ns] of a message whose first field is a ``std_msgs/Header``.

    Reads ``int32 sec`` and ``uint32 nanosec`` right after the 4-byte encapsulation
    header. ``None`` when the encapsulation is not plain CDR, the data is too short
    or the stamp is zero or negative (unset).
    """
    order = _PLAIN_CDR.get(bytes(data[:2]))
    if order is None or len(data) < 12:
        return None
    sec, nanosec = struct.unpack_from(f"{order}iI", data, 4)
    stamp = sec * 1_000_000_000 + nanosec
    return stamp if stamp > 0 else None
