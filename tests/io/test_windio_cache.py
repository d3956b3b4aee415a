"""The parsed-windIO cache (issue 15: a process that reads a windIO file pays the parse
and windIO's schema check once per machine, not once per process): what it serves
is windIO's own parse, an edited file is parsed again, a spoilt entry is replaced, and it
can be turned off. Kind: behaviour, against windIO's loader."""

from __future__ import annotations

import shutil

import pytest

from fowtsim.io import windio
from fowtsim.io.errors import InputFileError
from fowtsim.io.turbines import windio_example


@pytest.fixture
def iea15(tmp_path, monkeypatch):
    monkeypatch.setenv("FOWTSIM_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("FOWTSIM_WINDIO_CACHE", raising=False)
    copy = tmp_path / "iea15.yaml"
    shutil.copy(windio_example("IEA-15-240-RWT_VolturnUS-S.yaml"), copy)
    return copy


def _entries(tmp_path):
    return sorted((tmp_path / "cache" / "windio").glob("*.json"))


def _no_parse(*args, **kwargs):
    raise AssertionError("windIO parsed the file again")


def test_a_second_process_reads_windios_parse_from_the_cache(iea15, tmp_path, monkeypatch):
    import windIO

    own = windIO.load_yaml(str(iea15))
    first = windio._cached_parse(iea15)
    assert first == own and len(_entries(tmp_path)) == 1
    # a new process: no parse (neither libyaml's nor windIO's), the same dict
    monkeypatch.setattr(windio, "load_yaml12", _no_parse)
    monkeypatch.setattr(windIO, "load_yaml", _no_parse)
    assert windio._cached_parse(iea15) == own


def test_an_edited_file_is_parsed_and_checked_again(iea15, tmp_path, monkeypatch):
    windio._cached_parse(iea15)
    text = iea15.read_text()
    edited = text.replace("name: IEA 15MW", "name: IEA 15MW edited", 1)
    assert edited != text
    iea15.write_text(edited)
    calls = []
    original = windio.load_yaml12
    monkeypatch.setattr(windio, "load_yaml12", lambda path, *a: calls.append(path) or original(path, *a))
    windio._cached_parse(iea15)
    assert calls.count(iea15) == 1 and len(_entries(tmp_path)) == 2
    # a file that breaks windIO's schema is never served from anywhere
    iea15.write_text(text.replace("components:", "componentz:", 1))
    with pytest.raises(InputFileError, match="no 'components' block"):
        windio._cached_parse(iea15)


def test_a_spoilt_entry_is_parsed_again(iea15, tmp_path):
    own = windio._cached_parse(iea15)
    (entry,) = _entries(tmp_path)
    entry.write_text('{"components": ')  # cut short
    assert windio._cached_parse(iea15) == own
    assert windio._cached_parse(iea15) == own  # and stored whole again


def test_the_cache_can_be_turned_off(iea15, tmp_path, monkeypatch):
    monkeypatch.setenv("FOWTSIM_WINDIO_CACHE", "off")
    windio._cached_parse(iea15)
    assert _entries(tmp_path) == []
