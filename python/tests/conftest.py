import os
import pathlib
import shutil

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def program():
    """The sixdof program of this checkout (built by `cargo test --workspace`), to
    compare the package's numbers and messages with."""
    for path in (os.environ.get("SIXDOF_PROGRAM"), ROOT / "target/debug/sixdof",
                 ROOT / "target/release/sixdof", shutil.which("sixdof")):
        if path and pathlib.Path(path).is_file():
            return str(path)
    pytest.skip("the sixdof program is not built (cargo build -p sixdof-cli)")


@pytest.fixture(scope="session")
def root():
    return ROOT
