"""director_dagger's reader of the labels datasets written by src/server/directorDataset.ts."""

import json

import numpy as np
import pytest

from cascade_train.director_dagger import LABELS_FORMAT, load_labels


def write(path, header, floats):
    path.write_bytes((json.dumps(header) + "\n").encode() + np.asarray(floats, "<f4").tobytes())


def test_reads_obs_and_labels_in_order(tmp_path):
    obs = np.arange(6, dtype=np.float32).reshape(3, 2)
    labels = -np.arange(3, dtype=np.float32).reshape(3, 1)
    path = tmp_path / "d.bin"
    write(
        path,
        {"format": LABELS_FORMAT, "role": "catch", "rows": 3, "obsSize": 2, "actionSize": 1},
        np.concatenate([obs.ravel(), labels.ravel()]),
    )
    o, a, h = load_labels(path)
    assert np.array_equal(o, obs) and np.array_equal(a, labels) and h["role"] == "catch"


def test_refuses_a_wrong_format_or_size(tmp_path):
    path = tmp_path / "d.bin"
    write(path, {"format": "cascade-reference-dataset/1", "rows": 1, "obsSize": 1, "actionSize": 1}, [0, 0])
    with pytest.raises(ValueError, match="format"):
        load_labels(path)
    write(path, {"format": LABELS_FORMAT, "role": "catch", "rows": 2, "obsSize": 2, "actionSize": 1}, [0, 0, 0])
    with pytest.raises(ValueError, match="expected 6"):
        load_labels(path)


def test_director_algorithm_counts_rounds_instead_of_repeating_itself():
    from cascade_train.director_dagger import director_algorithm

    one = director_algorithm("behaviour cloning + DAgger of the reference controller (no RL updates)", 1)
    two = director_algorithm(one, 2)
    assert one.endswith(
        "; then 1 round of DAgger on the director's own juggling (learned policies in the loop, reference labels)"
    )
    assert two.startswith("behaviour cloning + DAgger of the reference controller (no RL updates); then 2 rounds of")
    assert two.count("director") == 1
