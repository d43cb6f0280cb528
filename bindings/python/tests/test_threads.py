"""Threads: separate models on several Python threads at once give what
sequential runs give; one model shared by threads is serialized, never torn."""

import threading

import numpy as np

import libhair


def build(seed):
    m = libhair.Model.example(seed=seed)
    return m.hash, m.strands.copy()


def run_threads(n, target):
    results = [None] * n
    errors = []
    barrier = threading.Barrier(n)

    def work(i):
        try:
            barrier.wait()
            results[i] = target(i)
        except BaseException as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    return results


def test_four_models_on_four_threads_equal_sequential_runs():
    sequential = [build(i + 1) for i in range(4)]
    parallel = run_threads(4, lambda i: build(i + 1))
    for (h1, s1), (h2, s2) in zip(sequential, parallel):
        assert h1 == h2
        assert np.array_equal(s1, s2)
    assert len({h for h, _s in sequential}) == 4


def test_threaded_update_equals_one_thread(example):
    one = example.strands.copy()
    for threads in (2, 3, 7):
        example.invalidate()
        assert example.update(threads=threads) == example.strand_count
        assert np.array_equal(example.strands, one)
        assert example.stats.dirty_clusters == 0


def test_one_model_shared_by_threads_is_serialized(small):
    leaves = small.leaves()
    want = small.strands.copy()

    def work(i):
        for _ in range(20):
            leaf = leaves[i]
            g = leaf.gc
            leaf.set_gc(g)  # same GC: the strands come back the same
            small.update()
            _ = small.stats, small.hash, leaf.children, small.strands
        return True

    assert all(run_threads(4, work))
    assert np.array_equal(small.strands, want)
