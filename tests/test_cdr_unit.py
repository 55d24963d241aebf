"""Unit test (no graph): what the raw codec writes rclpy and rosbags read as the same message,
and what rclpy writes the codec reads, for every message type of the graph, with random
values and strings."""
import zlib

import numpy as np
import pytest
from rclpy.serialization import deserialize_message, serialize_message

from fspk_core.runtime import ros
from fspk_core.recording.bag import canonical
from fspk_core.runtime.cdr import Codec, CodecError, _flatten
from fspk_core.runtime.msgdefs import all_msg_names

pytestmark = pytest.mark.unit


def _random_plain(type_name, rng):
    codec = Codec(type_name)
    plain = codec.plain(0, 0, {})
    for leaf, typ, length in _flatten(type_name):
        n = int(rng.integers(0, 5)) if length == -1 else length

        def one():
            if typ == "string":
                return "".join(rng.choice(list("abcXYZ:_ "), int(rng.integers(0, 9))))
            if typ == "boolean":
                return bool(rng.random() < 0.5)
            if typ == "double":
                return float(rng.normal() * 10.0 ** int(rng.integers(-3, 6)))
            if typ == "float":      # a value float32 holds exactly
                return float(np.float32(rng.normal()))
            return int(rng.integers(0, 2**31 if typ.endswith("64") else 100))
        plain[leaf] = one() if length is None else [one() for _ in range(n)]
    return codec, plain


def _rclpy_message(type_name, plain):
    cls = ros.msg_class(type_name)
    msg = cls()
    for leaf, typ, length in _flatten(type_name):
        *path, last = leaf.split(".")
        holder = msg
        for part in path:
            holder = getattr(holder, part)
        value = plain[leaf]
        setattr(holder, last, bytes(value) if typ in ("uint8", "octet") and length else value)
    return cls, msg


TYPES = [f"fspk_msgs/msg/{n}" for n in all_msg_names()] + ["sensor_msgs/msg/Imu",
                                                            "sensor_msgs/msg/Joy"]


@pytest.mark.parametrize("type_name", TYPES)
def test_codec_and_rclpy_read_each_others_bytes(type_name):
    rng = np.random.default_rng(zlib.crc32(type_name.encode()))
    for _ in range(20):
        codec, plain = _random_plain(type_name, rng)
        cls, msg = _rclpy_message(type_name, plain)
        raw = serialize_message(msg)
        mine = codec.encode(plain)
        assert deserialize_message(mine, cls) == msg
        assert bytes(canonical(mine, type_name)) == mine        # rosbags reads it, as it is
        back = codec.values(raw)
        for leaf in plain:
            a, b = back[leaf], plain[leaf]
            assert (list(a) if isinstance(a, tuple) else a) == b, leaf


def test_a_nested_message_is_one_array_to_a_model():
    codec = Codec("sensor_msgs/msg/Imu")
    raw = codec.encode(codec.plain(3, 0, {"orientation": np.array([[0.0, 0.1, 0.2, 0.9]])}))
    assert codec.fields(raw)["orientation"].tolist() == [[0.0, 0.1, 0.2, 0.9]]


def test_fields_follow_the_batch_convention():
    codec = Codec("fspk_msgs/msg/EngineOutputs")
    plain = codec.plain(7, 140_000_000, {"thrust_engine": np.array([[1.0, 2.0, 3.0, 4.0]]),
                                         "failed_engine": np.array([3]),
                                         "running": np.array([[True, False, True, True]])})
    f = codec.fields(codec.encode(plain))
    assert f["thrust_engine"].shape == (1, 4) and f["thrust_engine"].dtype == float
    assert f["thrust"].shape == (1,) and f["thrust"][0] == 0.0
    assert f["failed_engine"].tolist() == [3] and f["running"].dtype == bool
    assert "frame" not in f and "header" not in f and "header.stamp.sec" not in f
    assert codec.values(codec.encode(plain))["frame"] == 7


def test_a_wrong_array_length_is_named():
    codec = Codec("fspk_msgs/msg/EngineOutputs")
    plain = codec.plain(0, 0, {})
    plain["thrust_engine"] = [1.0, 2.0]
    with pytest.raises(CodecError, match="EngineOutputs.thrust_engine: needs 4 values, got 2"):
        codec.encode(plain)


def test_strings_from_the_batch_convention():
    codec = Codec("fspk_msgs/msg/Instruments")
    plain = codec.plain(0, 0, {"analog_names": np.array([["asi", "vsi"]]), "analog": [[1.0, 2.0]]})
    assert plain["analog_names"] == ["asi", "vsi"] and plain["analog"] == [1.0, 2.0]
    trim = Codec("fspk_msgs/msg/TrimValues")
    assert trim.plain(0, 0, {"status": np.array(["converged"])})["status"] == "converged"


@pytest.mark.parametrize("field, value", [("thrust", np.nan), ("k_ef", np.inf),
                                          ("thrust_engine", [[1.0, -np.inf, 0.0, 0.0]])])
def test_finite_finds_a_non_finite_float_in_one_sum(field, value):
    codec = Codec("fspk_msgs/msg/EngineOutputs")
    assert codec.finite(codec.plain(0, 0, {"thrust": np.array([2.0e5])}))
    assert not codec.finite(codec.plain(0, 0, {field: np.array(value, dtype=float).reshape(
        (1, -1) if field == "thrust_engine" else (1,))}))


def test_readers_of_the_same_bytes_share_one_decoding():
    codec = Codec("fspk_msgs/msg/EngineOutputs")
    plain = codec.plain(4, 0, {"thrust": np.array([3.0])})
    first = codec.values(codec.encode(plain))
    assert codec.values(codec.encode(plain)) is first        # equal bytes: decoded once
    plain["thrust"] = 4.0
    assert codec.values(codec.encode(plain))["thrust"] == 4.0 and first["thrust"] == 3.0


def _output_checker(finite_outputs=True):
    """A section node's output check without a node (unit test): its participant's."""
    from fspk_core.contract.model import SectionModel
    from fspk_core.runtime.participant import ParticipantCore
    topic = "engine/outputs"

    class Engine(SectionModel):
        outputs = (topic,)

        def step(self, frame, inputs):
            return {}
    core = ParticipantCore(Engine, "engine", {topic: "fspk/body"}, finite_outputs=finite_outputs)
    return lambda values: core._plain_output(topic, 5, 100_000_000, values, 7)


def test_a_non_finite_output_is_named_and_a_huge_finite_one_published():
    check = _output_checker()
    with pytest.raises(ValueError, match="output engine/outputs field c_j is nan"):
        check({"thrust": np.array([1.0]), "c_j": np.array([np.nan])})
    # the one-sum check overflows here; the field-by-field look finds every value finite
    huge = check({"thrust": np.array([1.5e308]), "f_g_max": np.array([1.5e308])})
    assert huge["thrust"] == 1.5e308 and huge["frame"] == 5
    # an integer field given NaN is named as a non-finite value, not as int()'s error
    with pytest.raises(ValueError, match="field failed_engine is nan"):
        check({"failed_engine": np.array([np.nan])})
    assert _output_checker(False)({"c_j": np.array([np.inf])})["c_j"] == np.inf
