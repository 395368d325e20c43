"""The imuq CAN message set (docs/can-protocol.md, docs/imuq.dbc) from Python, by the C codec.

    >>> frame = imuq.can.encode("IMUQ_QUAT", {"quat": (1, 0, 0, 0)}, node=3)
    >>> imuq.can.decode(frame.id, frame.data)["quat"]

Values (dict keys, physical units): quat (w, x, y, z); euler (roll, pitch, yaw) rad;
gyr_rad_s (3,); acc_m_s2 (3,); flags; rejected_samples; errors; sample_count; timestamp_us.
"""
from collections import namedtuple

from . import _imuq
from ._imuq import ImuqError

MESSAGES = tuple(getattr(_imuq, f"CAN_MSG_NAME_{i}") for i in range(_imuq.CAN_MSG_COUNT))
DEFAULT_BASE_ID = _imuq.CAN_DEFAULT_BASE_ID

Frame = namedtuple("Frame", "id data fd extended")
Decoded = namedtuple("Decoded", "msg node counter lost repeated values")


def _msg_index(msg):
    if isinstance(msg, str):
        if msg not in MESSAGES:
            raise _err(-9, "IMUQ_ERR_UNKNOWN_ID", f"unknown message {msg!r}; one of {MESSAGES}")
        return MESSAGES.index(msg)
    return int(msg)


def _err(status, name, msg):
    e = ImuqError(msg)
    e.status, e.name, e.index = status, name, None
    return e


def encode(msg, values, counter=0, node=0, base_id=DEFAULT_BASE_ID, extended=False):
    """One frame of message msg ("IMUQ_QUAT", ... or its index) from a values dict (absent
    keys are zero). Saturation and non-finite replacement as in imuq_can_encode (the frame
    is still valid). Returns Frame(id, data: bytes, fd, extended)."""
    fid, data, fd, _status = _imuq.can_encode(_msg_index(msg), dict(values), int(counter),
                                              int(node), int(base_id), bool(extended))
    return Frame(fid, data, bool(fd), bool(extended))


class Decoder:
    """Receive state (the last counter per node and message), as imuq_can_rx_t."""

    def __init__(self, base_id=DEFAULT_BASE_ID, extended=False, node_mask=0xFFFF):
        self._c = _imuq.Decoder(base_id=base_id, extended=extended, node_mask=node_mask)

    def decode(self, id, data, fd=None, extended=False, strict=True):
        """Decodes one frame -> Decoded(msg name, node, counter, lost, repeated, values).

        fd defaults to len(data) > 8. Raises ImuqError (IMUQ_ERR_UNKNOWN_ID, _LENGTH, _CRC,
        and with strict=True also _NOT_FINITE, _DEGENERATE) as imuq_can_rx_decode reports;
        with strict=False those last two return the decoded (fallback) values. A counter jump
        or repeat is not an error (IMUQ_INFO_SEQUENCE): Decoded.lost and .repeated say so."""
        data = bytes(data)
        if fd is None:
            fd = len(data) > 8
        st, msg, node, counter, lost, repeated, values = self._c.decode(int(id), data, bool(fd),
                                                                        bool(extended))
        soft = st in (-2, -3)
        if st < 0 and (strict or not soft):
            raise _err(st, _imuq.status_name(st), f"frame 0x{int(id):X}: {_imuq.status_name(st)}")
        return Decoded(MESSAGES[msg], node, counter, lost, bool(repeated), values)


def decode(id, data, fd=None, extended=False, base_id=DEFAULT_BASE_ID):
    """Stateless decode of one frame (no counter check); see Decoder.decode."""
    return Decoder(base_id=base_id, extended=extended).decode(id, data, fd, extended).values
