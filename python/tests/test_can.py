"""imuq.can: encode/decode round trips of every message, and each decoder error."""
import math

import pytest

import imuq
from imuq import ImuqError, can

VALUES = {
    "quat": (0.5, 0.5, -0.5, 0.5),
    "euler": (0.1, -0.2, 3.0),
    "gyr_rad_s": (0.123, -1.5, 2.0),
    "acc_m_s2": (0.5, -9.81, 12.0),
    "flags": 0x31,
    "rejected_samples": 7,
    "errors": 2,
    "sample_count": 1234,
    "timestamp_us": 5_000_000,
}


def test_messages_AreTheDbcNames():
    assert can.MESSAGES == ("IMUQ_QUAT", "IMUQ_EULER", "IMUQ_GYRO", "IMUQ_ACCEL", "IMUQ_STATUS", "IMUQ_FD_STATE")


@pytest.mark.parametrize("msg", can.MESSAGES)
def test_roundtrip_EveryMessage(msg):
    fr = can.encode(msg, VALUES, counter=3, node=5)
    assert fr.id == 0x100 + 0x10 * can.MESSAGES.index(msg) + 5
    assert len(fr.data) == (64 if msg == "IMUQ_FD_STATE" else 8) and fr.fd == (msg == "IMUQ_FD_STATE")
    d = can.Decoder().decode(fr.id, fr.data)
    assert d.msg == msg and d.node == 5 and d.counter == (0 if msg == "IMUQ_QUAT" else 3)
    v = d.values
    if msg in ("IMUQ_QUAT", "IMUQ_FD_STATE"):
        assert v["quat"] == pytest.approx(VALUES["quat"], abs=1e-4)
    if msg in ("IMUQ_EULER", "IMUQ_FD_STATE"):
        assert v["euler"] == pytest.approx(VALUES["euler"], abs=2e-4)
    if msg in ("IMUQ_GYRO", "IMUQ_FD_STATE"):
        assert v["gyr_rad_s"] == pytest.approx(VALUES["gyr_rad_s"], abs=1e-3)
    if msg in ("IMUQ_ACCEL", "IMUQ_FD_STATE"):
        assert v["acc_m_s2"] == pytest.approx(VALUES["acc_m_s2"], abs=1e-2)
    if msg == "IMUQ_STATUS":
        assert (v["flags"], v["rejected_samples"], v["errors"], v["sample_count"]) == (0x31, 7, 2, 1234)
    if msg == "IMUQ_FD_STATE":
        assert v["timestamp_us"] == 5_000_000


def test_quat_wire_IsLittleEndianInt16():
    fr = can.encode("IMUQ_QUAT", {"quat": (1.0, 0.0, 0.0, -0.5)})
    assert fr.data[:2] == (16384).to_bytes(2, "little") and fr.data[6:8] == (-8192 & 0xFFFF).to_bytes(2, "little")


def test_extended_ids():
    fr = can.encode("IMUQ_GYRO", VALUES, base_id=0x18FF0000, extended=True, node=15)
    assert fr.id == 0x18FF0000 + 0x20 + 15 and fr.extended
    assert can.decode(fr.id, fr.data, extended=True, base_id=0x18FF0000)["gyr_rad_s"][0] == pytest.approx(0.123, abs=1e-3)


def test_nonfinite_IsSentAsZero():
    fr = can.encode("IMUQ_GYRO", {"gyr_rad_s": (math.nan, 1.0, 0.0)})
    assert can.decode(fr.id, fr.data)["gyr_rad_s"][0] == 0.0


def err(fn, *a, **k):
    with pytest.raises(ImuqError) as e:
        fn(*a, **k)
    return e.value.name


def test_decoder_Errors():
    fr = can.encode("IMUQ_EULER", VALUES, counter=1)
    bad = bytearray(fr.data)
    bad[3] ^= 0x01
    assert err(can.decode, fr.id, bytes(bad)) == "IMUQ_ERR_CRC"
    assert err(can.decode, fr.id, fr.data[:7]) == "IMUQ_ERR_LENGTH"
    assert err(can.decode, 0x7FF, fr.data) == "IMUQ_ERR_UNKNOWN_ID"
    assert err(can.Decoder().decode, fr.id, fr.data, extended=True) == "IMUQ_ERR_UNKNOWN_ID"
    assert err(can.decode, fr.id, bytes(65)) == "IMUQ_ERR_LENGTH"
    rx = can.Decoder()
    rx.decode(fr.id, fr.data)
    later = can.encode("IMUQ_EULER", VALUES, counter=4)
    jumped = rx.decode(later.id, later.data)  # IMUQ_INFO_SEQUENCE: valid, not an error
    assert jumped.lost == 2 and not jumped.repeated
    again = can.encode("IMUQ_EULER", VALUES, counter=5)
    assert rx.decode(again.id, again.data).counter == 5
    d = rx.decode(again.id, again.data, strict=False)
    assert d.repeated and d.lost == 0
    only3 = can.Decoder(node_mask=1 << 3)
    assert err(only3.decode, fr.id, fr.data) == "IMUQ_ERR_UNKNOWN_ID"


def test_zero_quaternion_IsDegenerate():
    fr = can.encode("IMUQ_QUAT", {"quat": (0.0, 0.0, 0.0, 0.0)})
    assert err(can.decode, fr.id, fr.data) in ("IMUQ_ERR_DEGENERATE",)


def test_encoder_Errors():
    assert err(can.encode, "IMUQ_NOPE", VALUES) == "IMUQ_ERR_UNKNOWN_ID"
    assert err(can.encode, 9, VALUES) == "IMUQ_ERR_UNKNOWN_ID"
    assert err(can.encode, "IMUQ_QUAT", VALUES, node=16) == "IMUQ_ERR_RANGE"
    assert err(can.encode, "IMUQ_EULER", VALUES, counter=256) == "IMUQ_ERR_RANGE"
    assert err(can.encode, "IMUQ_FD_STATE", VALUES, base_id=0x7C0) == "IMUQ_ERR_RANGE"  # id past 0x7FF
    assert err(can.Decoder, base_id=1 << 30) == "IMUQ_ERR_CONFIG"
    with pytest.raises(TypeError):
        can.encode("IMUQ_QUAT", {"quat": (1.0,)})
