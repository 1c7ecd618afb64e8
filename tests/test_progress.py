"""meshlap._progress: one rule for when a progress bar is drawn."""

from meshlap import _progress


def test_quiet_when_stderr_is_not_a_terminal_and_no_kernel():
    # pytest captures stderr (not a terminal) and runs no Jupyter kernel
    with _progress.bar(10, desc="x", unit="step") as bar:
        assert bar.disable


def test_forced_on_and_off_and_never_for_one_step():
    with _progress.bar(10, enabled=True, desc="x", unit="step") as bar:
        assert not bar.disable
    with _progress.bar(10, enabled=False, desc="x", unit="step") as bar:
        assert bar.disable
    with _progress.bar(1, enabled=True, desc="x", unit="step") as bar:
        assert bar.disable
