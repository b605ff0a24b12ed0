import numpy as np
import pytest

import psd


def test_construction_normalises_weights_and_names_default():
    s = psd.SampleSet([[1.0, 2.0], [3.0, 4.0]], weights=[1, 3])
    assert len(s) == 2 and s.num_features == 2
    assert s.names == ["f0", "f1"]
    np.testing.assert_array_equal(s.weights, [0.25, 0.75])
    np.testing.assert_array_equal(s.features, [[1, 2], [3, 4]])
    assert s.labels == [] and s.ids == []


def test_views_are_read_only_and_not_copied_per_access():
    s = psd.SampleSet(np.arange(6.0).reshape(3, 2))
    f1, f2 = s.features, s.features
    assert np.shares_memory(f1, f2)  # both views of the set's own storage
    assert not f1.flags.writeable
    with pytest.raises(ValueError):
        f1[0, 0] = 7


def test_set_is_immutable_after_validation():
    data = np.array([[1.0, 2.0], [3.0, 4.0]])
    s = psd.SampleSet(data)
    data[0, 0] = 100.0  # the caller's array changes, the validated set does not
    assert s.features[0, 0] == 1.0


def test_float32_strided_and_list_inputs_give_the_same_set():
    base = np.array([[1.5, 2.0, 9.0], [3.0, 4.25, 9.0]])
    reference = psd.SampleSet(base[:, :2].copy())
    for features in (base[:, :2], base[:, :2].astype(np.float32), base[:, :2].tolist(), np.asfortranarray(base[:, :2])):
        np.testing.assert_array_equal(psd.SampleSet(features).features, reference.features)


def test_csv_round_trip(tmp_path, two_modes):
    s = psd.read_csv(two_modes / "demos.csv")
    assert s.names == ["time", "risk"] and s.labels[:1] == ["careful"] and s.ids[0] == "a1"
    out = tmp_path / "copy.csv"
    psd.write_csv(out, s)
    back = psd.read_csv(str(out))
    np.testing.assert_array_equal(back.features, s.features)
    np.testing.assert_allclose(back.weights, s.weights, rtol=1e-15)  # renormalised on read
    assert back.labels == s.labels and back.ids == s.ids


def test_subset_and_reordered():
    s = psd.SampleSet([[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]], names=["a", "b"], labels=["x", "y", "z"])
    sub = s.subset([2, 0])
    np.testing.assert_array_equal(sub.features, [[5, 6], [1, 2]])
    assert sub.labels == ["z", "x"]
    np.testing.assert_array_equal(s.reordered(["b", "a"]).features[:, 0], [2, 4, 6])


@pytest.mark.parametrize("kwargs, message", [
    ({"features": [1.0, 2.0]}, "2-D"),
    ({"features": [[1.0, np.nan]]}, "finite"),
    ({"features": np.zeros((0, 2))}, "at least one trajectory"),
    ({"features": [[1.0], [2.0]], "weights": [1.0]}, "1 weights for 2"),
    ({"features": [[1.0], [2.0]], "weights": [0.0, 0.0]}, "all weights are zero"),
    ({"features": [[1.0], [2.0]], "weights": [-1.0, 2.0]}, ">= 0"),
    ({"features": [[1.0, 2.0]], "names": ["a", "a"]}, "duplicate"),
    ({"features": [["x", 2.0]]}, "array of numbers"),
])
def test_invalid_sets_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        psd.SampleSet(**kwargs)
