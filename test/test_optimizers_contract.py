"""The contract every optimizer keeps, parametrized over all registered algorithms."""
import numpy as np
import pytest

from swimmer_ros.errors import ParameterError
from swimmer_ros.optimizers import (
    Bounds,
    available_optimizers,
    load_checkpoint,
    make_optimizer,
    run,
    save_checkpoint,
)
from swimmer_ros.optimizers.errors import OptimizerParameterError

ALGORITHMS = available_optimizers()
BOX = Bounds([-5.0, -5.0, 0.2, 1.0], [5.0, 5.0, 3.0, 5.0], names=("a", "b", "wavelength", "T"))
CENTER = np.array([1.234, -2.1, 0.5, 3.3])


def sphere(x):
    """Maximum 0 at CENTER; (n, 4) -> (n,)."""
    return -np.sum((x - CENTER) ** 2, axis=1)


def rastrigin(x):
    """Negated Rastrigin: maximum 0 at the origin amid a grid of local maxima."""
    return -(10.0 * x.shape[1] + np.sum(x ** 2 - 10.0 * np.cos(2 * np.pi * x), axis=1))


def corner(x):
    """Linear, maximal at the corner (high, low, high, low): drives points into the walls."""
    return x @ np.array([1.0, -1.0, 1.0, -1.0])


def test_registry_holds_the_three_algorithms():
    assert set(ALGORITHMS) == {"pso", "ga", "cmaes"}


@pytest.mark.parametrize("name", ALGORITHMS)
def test_same_seed_same_run_other_seed_other_run(name):
    a = run(make_optimizer(name, BOX, population=12, seed=3), sphere, 8)
    b = run(make_optimizer(name, BOX, population=12, seed=3), sphere, 8)
    c = run(make_optimizer(name, BOX, population=12, seed=4), sphere, 8)
    assert np.array_equal(a.best_x, b.best_x)
    assert np.array_equal(a.history.mean, b.history.mean)
    assert not np.array_equal(a.history.mean, c.history.mean)
    assert (a.seed, c.seed, a.algorithm) == (3, 4, name)


@pytest.mark.parametrize("name", ALGORITHMS)
def test_unseeded_run_records_a_seed_that_repeats_it(name):
    first = run(make_optimizer(name, BOX, population=10), sphere, 4)
    again = run(make_optimizer(name, BOX, population=10, seed=first.seed), sphere, 4)
    assert np.array_equal(first.history.mean, again.history.mean)


@pytest.mark.parametrize("name", ALGORITHMS)
def test_every_point_asked_is_inside_the_bounds(name):
    asked = []

    def recording(x):
        asked.append(x)
        return corner(x)

    result = run(make_optimizer(name, BOX, population=20, seed=0), recording, 40)
    points = np.concatenate(asked)
    assert points.shape == (800, 4)
    assert np.all(points >= BOX.low) and np.all(points <= BOX.high)
    # It was pushed against the walls, and got near the best corner.
    best_corner = corner(np.array([[5.0, -5.0, 3.0, 1.0]]))[0]
    assert result.best_fitness > best_corner - 0.05 * (best_corner - corner(CENTER[None])[0])


@pytest.mark.parametrize("objective", [sphere, rastrigin])
@pytest.mark.parametrize("name", ALGORITHMS)
def test_beats_random_search_with_the_same_budget(name, objective):
    population, iterations = 30, 50
    box = BOX if objective is sphere else Bounds([-5.12] * 4, [5.12] * 4)
    seeds = range(5)
    found = [run(make_optimizer(name, box, population=population, seed=s), objective,
                 iterations).best_fitness for s in seeds]
    guessed = [objective(box.low + np.random.default_rng(s).random((population * iterations, 4))
                         * box.span).max() for s in seeds]
    # Both maxima are 0: the typical run must end at least twice as close as random guessing.
    assert np.median(found) > 0.5 * np.median(guessed)


@pytest.mark.parametrize("name", ALGORITHMS)
def test_history_records_every_iteration(name):
    result = run(make_optimizer(name, BOX, population=10, seed=1), rastrigin, 25)
    h = result.history
    assert (result.iterations, result.evaluations) == (25, 250)
    for series in (h.best_so_far, h.iteration_best, h.mean, h.evaluations):
        assert series.shape == (25,)
    assert np.array_equal(h.evaluations, 10 * np.arange(1, 26))
    assert np.all(np.diff(h.best_so_far) >= 0)
    assert np.all(h.best_so_far >= h.iteration_best) and np.all(h.iteration_best >= h.mean)
    assert h.best_so_far[-1] == result.best_fitness == h.iteration_best.max()
    assert rastrigin(result.best_x[None])[0] == result.best_fitness
    assert set(h.as_dict()) == {"best_so_far", "iteration_best", "mean", "evaluations"}


@pytest.mark.parametrize("name", ALGORITHMS)
def test_run_stops_at_the_evaluation_budget_and_resumes_to_the_iteration_target(name):
    opt = make_optimizer(name, BOX, population=10, seed=2)
    assert run(opt, sphere, 100, max_evaluations=55).evaluations == 50
    assert run(opt, sphere, 8).iterations == 8


@pytest.mark.parametrize("pending", [False, True], ids=["between-iterations", "after-ask"])
@pytest.mark.parametrize("name", ALGORITHMS)
def test_checkpoint_resume_is_bit_identical(name, pending, tmp_path):
    def make():
        return make_optimizer(name, BOX, population=12, seed=7)

    reference = make()
    run(reference, rastrigin, 6)
    if pending:
        reference.ask()
    snapshot = reference.state_dict()
    save_checkpoint(reference, tmp_path / "run.ckpt")
    expected = run(reference, rastrigin, 15)  # continuing must not disturb the snapshot

    in_memory = make()
    in_memory.load_state_dict(snapshot)
    from_disk = load_checkpoint(tmp_path / "run.ckpt")
    assert from_disk.iteration == 6
    for resumed in (in_memory, from_disk):
        got = run(resumed, rastrigin, 15)
        assert np.array_equal(got.best_x, expected.best_x)
        assert got.best_fitness == expected.best_fitness
        for key, series in expected.history.as_dict().items():
            assert got.history.as_dict()[key] == series
        assert np.array_equal(resumed.ask(), reference.ask())


@pytest.mark.parametrize("name", ALGORITHMS)
def test_state_from_another_configuration_is_refused(name):
    state = make_optimizer(name, BOX, population=12, seed=7).state_dict()
    with pytest.raises(OptimizerParameterError, match="population"):
        make_optimizer(name, BOX, population=14, seed=7).load_state_dict(state)
    other = next(n for n in ALGORITHMS if n != name)
    with pytest.raises(OptimizerParameterError, match="belongs to algorithm"):
        make_optimizer(other, BOX, population=12, seed=7).load_state_dict(state)


@pytest.mark.parametrize("name", ALGORITHMS)
def test_bad_configuration_is_refused_with_the_valid_choices(name):
    with pytest.raises(OptimizerParameterError, match="unknown option.*bogus.*valid options: ") as err:
        make_optimizer(name, BOX, population=10, bogus=1)
    assert isinstance(err.value, ParameterError) and isinstance(err.value, ValueError)
    with pytest.raises(OptimizerParameterError, match="population=1 "):
        make_optimizer(name, BOX, population=1)
    with pytest.raises(OptimizerParameterError, match="population=10.5 must be an integer"):
        make_optimizer(name, BOX, population=10.5)
    with pytest.raises(OptimizerParameterError, match="seed=-1 "):
        make_optimizer(name, BOX, population=10, seed=-1)
    with pytest.raises(OptimizerParameterError, match="bounds must be a Bounds"):
        make_optimizer(name, [(0, 1)] * 4, population=10)


def test_unknown_algorithm_lists_the_valid_names():
    with pytest.raises(OptimizerParameterError, match="'nelder'; valid names: cmaes, ga, pso"):
        make_optimizer("nelder", BOX, population=10)


@pytest.mark.parametrize("name", ALGORITHMS)
def test_tell_refuses_what_does_not_fit_the_ask(name):
    opt = make_optimizer(name, BOX, population=10, seed=0)
    with pytest.raises(OptimizerParameterError, match="needs a population from ask"):
        opt.tell(np.zeros(10))
    x = opt.ask()
    assert np.array_equal(opt.ask(), x)  # asking again gives the same population
    with pytest.raises(OptimizerParameterError, match=r"shape \(10, 1\), expected \(10,\)"):
        opt.tell(np.zeros((10, 1)))
    with pytest.raises(OptimizerParameterError, match=r"fitness\[3\]=nan is not finite"):
        opt.tell(np.where(np.arange(10) == 3, np.nan, 0.0))
    with pytest.raises(OptimizerParameterError, match="no iteration"):
        opt.result()
    opt.tell(sphere(x))
    assert opt.iteration == 1 and opt.evaluations == 10


@pytest.mark.parametrize("after_replace", [False, True], ids=["before-replace", "after-replace"])
def test_an_interrupt_while_checkpointing_stays_an_interrupt_and_loses_no_checkpoint(
        after_replace, tmp_path, monkeypatch):
    """SIGTERM (raised as KeyboardInterrupt) can land anywhere in the write, also just after
    the temporary file was moved into place: the caller must still see the interrupt."""
    import os

    from swimmer_ros.optimizers import base

    path = tmp_path / "run.ckpt"
    earlier = make_optimizer("pso", BOX, population=6, seed=1)
    save_checkpoint(earlier, path)
    later = make_optimizer("pso", BOX, population=6, seed=1)
    run(later, sphere, 3)
    real_replace = os.replace

    def interrupted_replace(src, dst):
        if after_replace:
            real_replace(src, dst)
        raise KeyboardInterrupt

    monkeypatch.setattr(base.os, "replace", interrupted_replace)
    with pytest.raises(KeyboardInterrupt):
        save_checkpoint(later, path)
    monkeypatch.undo()
    assert load_checkpoint(path).iteration == (3 if after_replace else 0)
    assert [p.name for p in tmp_path.iterdir()] == ["run.ckpt"]
