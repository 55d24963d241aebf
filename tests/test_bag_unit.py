"""Unit test (no ROS graph): the bag's MCAP chunk compression — each choice written as
rosbags writes a run's bag, read back the same by rosbags and by the mcap library, its
chunks compressed as chosen, rosbag2's metadata compression fields empty and the choice in
custom_data."""
from __future__ import annotations

import pytest
import yaml

from fspk_core.recording.bag import (COMPRESSION_KEY, COMPRESSIONS, BagWriter,
                                     read_messages)

pytestmark = pytest.mark.unit


def write_bag(folder, compression: str, frames: int = 120) -> list[tuple[str, int, bytes]]:
    writer = BagWriter(folder, "/fspk", compression)
    written = []
    for k in range(frames):
        text = f"frame {k}: " + "the same words again and again " * 20
        writer.write_string("/fspk/run_config", k * 20_000_000, text)
        written.append(("/fspk/run_config", k * 20_000_000, text))
        if k % 50 == 49:
            writer.flush()                      # a chunk a second, as the recorder does
    writer.close()
    return written


@pytest.mark.parametrize("compression", COMPRESSIONS)
def test_a_compressed_bag_reads_back_the_same_everywhere(tmp_path, compression):
    from mcap.reader import make_reader
    from mcap.records import ChunkIndex
    from fspk_core.recording.bag import deserialize
    written = write_bag(tmp_path / "bag", compression)
    got = [(t, ts, deserialize(raw, "std_msgs/msg/String").data)
           for t, ts, raw in read_messages(tmp_path / "bag")]
    assert got == written                                     # rosbags
    with open(tmp_path / "bag" / "bag.mcap", "rb") as f:      # the mcap library
        reader = make_reader(f)
        assert sum(1 for _ in reader.iter_messages()) == len(written)
        chunks = reader.get_summary().chunk_indexes
    assert len(chunks) == 3 and all(isinstance(c, ChunkIndex) for c in chunks)
    assert {c.compression for c in chunks} == {"" if compression == "none" else compression}
    if compression != "none":
        assert all(c.compressed_size * 5 < c.uncompressed_size for c in chunks)
    md = yaml.safe_load((tmp_path / "bag" / "metadata.yaml").read_text())[
        "rosbag2_bagfile_information"]
    assert md["compression_mode"] == "" and md["compression_format"] == ""
    assert md["custom_data"] == {COMPRESSION_KEY: compression}


def test_an_unknown_compression_is_refused_naming_the_choices(tmp_path):
    with pytest.raises(ValueError, match="bag compression 'gzip': one of none, lz4, zstd"):
        BagWriter(tmp_path / "bag", "/fspk", "gzip")
