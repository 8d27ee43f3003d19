"""scorelife.ray: the same documents as Ray tasks, on a local Ray of two CPUs."""

import pytest

import scorelife
import scorelife.ray as sray
from conftest import cli_json, cli_jsonl, same_bits

import ray


def test_without_ray_init_it_refuses():
    assert not ray.is_initialized()
    with pytest.raises(RuntimeError, match=r"^call ray.init\(\) first$"):
        sray.basin(scorelife.Params())
    with pytest.raises(RuntimeError, match=r"^call ray.init\(\) first$"):
        sray.sweep(scorelife.Params())


@pytest.fixture(scope="module")
def local_ray(tmp_path_factory):
    ray.init(
        num_cpus=2,
        include_dashboard=False,
        object_store_memory=80 * 1024 * 1024,
        _temp_dir=str(tmp_path_factory.mktemp("ray")),
        log_to_driver=False,
    )
    try:
        yield ray
    finally:
        ray.shutdown()


def test_ray_basin_is_the_figures_json(local_ray):
    params = scorelife.Params(horizon=40, samples=60)
    document = cli_json("--horizon", "40", "--samples", "60", "--figure", "basin", "--cells", "5x4", "--steps", "60", "--json", "-")
    result = sray.basin(params, cells=(5, 4), steps=60)
    assert same_bits(result, document)
    part = sray.basin(params, cells=(5, 4), rows=[3, 1], steps=60)
    assert part["rows"].tolist() == [1, 3]
    assert same_bits(part, scorelife.basin(params, cells=(5, 4), rows=[1, 3], steps=60))


def test_ray_sweep_is_the_jsonl_rows(local_ray):
    params = scorelife.Params(horizon=30, samples=40)
    rows = cli_jsonl("--horizon", "30", "--samples", "40", "--sweep", "gamma=0.6,0.8", "--seeds", "0-1", "--steps", "25", "--jsonl", "-")
    assert same_bits(sray.sweep(params, sweep={"gamma": [0.6, 0.8]}, seeds=range(2), steps=25), rows)
    shard = sray.sweep(params, sweep={"gamma": [0.6, 0.8]}, seeds=range(2), shard=(1, 2), steps=25)
    assert same_bits(shard, rows[0::2])
    with pytest.raises(ValueError, match="^--sweep gamma=3: "):
        sray.sweep(params, sweep={"gamma": [3]})
