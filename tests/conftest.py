from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

ROOT = Path(__file__).resolve().parent.parent
TEST_DATA = ROOT / "tests" / "data"
DATASETS = ROOT / "datasets" / "real"
SHARED_REAL = ROOT.parent / "shared" / "data" / "real"


@pytest.fixture
def write(tmp_path):
    """write(name, text, encoding='utf-8') -> path of a new file in tmp_path."""
    def _write(name, text, encoding="utf-8"):
        path = tmp_path / name
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_bytes(text.encode(encoding))
        return path
    return _write
