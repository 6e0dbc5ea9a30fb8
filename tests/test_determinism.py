"""The same ``hitmem run`` twice writes the same bytes: an episode is a pure function of (task, method, seed).

Only the wall-clock fields of a row may differ: ``wall_s`` and ``timing`` (``EpisodeResult`` keeps every
wall-clock figure in those two). Everything else in ``episodes.jsonl`` (key order and float formatting included),
and ``summary.csv`` and ``table.md`` (derived from the rows, no times in them), must be byte-identical. Both runs
are in this process, so the second replays the pre-exploration from the in-process cache: the test also checks
that a cached exploration changes nothing downstream. The disk cache goes to a temporary folder.
"""

from __future__ import annotations

import json

import pytest

from hitmem_cli.cli import main

WALL_TIME_FIELDS = ("wall_s", "timing")


def _run(out) -> None:
    with pytest.raises(SystemExit) as e:
        main(["run", "--method", "hitmem", "--tasks", "smoke_kitchen", "--workers", "1", "--out", str(out)])
    assert e.value.code == 0


def _without_wall_times(line: str) -> str:
    """The row re-serialised without its wall-clock fields; first checks that the line is the canonical
    serialisation of its row, so comparing these strings compares the file's bytes."""
    row = json.loads(line)
    assert json.dumps(row, sort_keys=True) == line, "episodes.jsonl rows are written canonically"
    assert isinstance(row["wall_s"], float) and isinstance(row["timing"], dict)
    for k in WALL_TIME_FIELDS:
        del row[k]
    return json.dumps(row, sort_keys=True)


def test_the_same_run_twice_gives_the_same_files(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("HITMEM_CACHE_DIR", str(tmp_path / "cache"))
    a, b = tmp_path / "a", tmp_path / "b"
    _run(a)
    _run(b)
    capsys.readouterr()
    rows_a, rows_b = ((d / "episodes.jsonl").read_text().splitlines() for d in (a, b))
    assert len(rows_a) == len(rows_b) == 1
    assert not json.loads(rows_a[0])["error"]
    assert [_without_wall_times(x) for x in rows_a] == [_without_wall_times(x) for x in rows_b]
    for name in ("summary.csv", "table.md"):
        text = (a / name).read_text()
        assert "wall" not in text and (b / name).read_text() == text, name
