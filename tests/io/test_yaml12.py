"""windIO's YAML read by libyaml (fowtsim.io.yaml12, issue 15: 1.2-1.3 s of ruamel's
pure-Python parse on every first run): the document must be the one windIO's own reader
(ruamel, YAML 1.2) gives, the same keys in the same order, the same types and values,
and whatever libyaml would read otherwise goes to windIO's reader. Kind: against windIO's
loader (ruamel), an independent implementation of YAML 1.2."""

from __future__ import annotations

import math

import pytest

from fowtsim.io.turbines import windio_example
from fowtsim.io.yaml12 import load_yaml12


def _same(a, b, where="") -> None:
    """Equal as documents: types, values (NaN as NaN), the order of every mapping's keys."""
    assert type(a) is type(b), f"{where}: {type(a).__name__} {a!r} against {type(b).__name__} {b!r}"
    if isinstance(a, dict):
        assert list(a) == list(b), f"{where}: keys {list(a)} against {list(b)}"
        for key in a:
            _same(a[key], b[key], f"{where}/{key}")
    elif isinstance(a, list):
        assert len(a) == len(b), f"{where}: {len(a)} items against {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{where}[{i}]")
    elif isinstance(a, float) and math.isnan(a):
        assert math.isnan(b), where
    else:
        assert a == b, f"{where}: {a!r} against {b!r}"
        if isinstance(a, float):
            assert math.copysign(1.0, a) == math.copysign(1.0, b), f"{where}: the sign of {a!r}"


def _unused_fallback(path):
    raise AssertionError(f"{path} went to windIO's reader")


def _windio(path):
    import windIO

    return windIO.load_yaml(path)


@pytest.mark.parametrize("path", [windio_example("IEA-15-240-RWT_VolturnUS-S.yaml"), "schema"])
def test_windios_files_read_as_windio_reads_them(path):
    if path == "schema":  # anchors and merge keys, and the 1.2 float 1e+10 (a string in YAML 1.1)
        from windIO.schemas import schemaPath

        path = schemaPath / "turbine" / "turbine_schema.yaml"
    _same(load_yaml12(path, _unused_fallback), _windio(path))


SCALARS = """\
exponent: 1e5
exponent_signed: 1E+10
negative_zero: -0.0
dot_first: .5
dot_last: 5.
signed_dot: +.5
underscored_float: 0.1_2
inf: .inf
minus_inf: -.Inf
nan: .NaN
hex: 0x1F
octal: 0o17
binary: 0b101
underscored_int: 1_000
leading_zero: 017
plus: +5
minus: -12
zero: 0
yes_11: yes
no_11: no
on_11: on
off_11: off
y_11: y
true_12: True
TRUE_12: TRUE
mixed_case: tRue
tilde: ~
null_word: Null
empty:
sexagesimal_11: 12:30
quoted: "1e5"
single_quoted: '017'
text: a plain string
"=": value key
1: an integer key
list: [1, 2.5, three, null, false]
base: &base {a: 1, b: 2}
merged:
  <<: *base
  b: 3
  c: 4
merged_list:
  <<: [*base, {d: 5}]
  e: 6
"""


def test_plain_scalars_resolve_as_yaml_12_does(tmp_path):
    path = tmp_path / "scalars.yaml"
    path.write_text(SCALARS)
    got = load_yaml12(path, _unused_fallback)
    _same(got, _windio(path))
    assert got["exponent_signed"] == 1e10 and got["yes_11"] == "yes" and got["sexagesimal_11"] == "12:30"


@pytest.mark.parametrize("text", [
    "%YAML 1.1\n---\na: yes\n",          # another version's resolver
    "when: 2001-12-14\n",               # a timestamp
    "a: 1\na: 2\n",                     # a key given twice: ruamel refuses it
    "a: &x {b: 1}\nc:\n  <<: *x\n  <<: *x\n",  # two merge keys in one mapping
    "a: =\n",                           # the value tag
    "a: !include other.yaml\n",         # windIO's include
    "a: [1, 2\n",                       # malformed: ruamel's error, not libyaml's
])
def test_what_libyaml_could_read_otherwise_goes_to_windio(tmp_path, text):
    path = tmp_path / "doc.yaml"
    path.write_text(text)
    sent = []
    got = load_yaml12(path, lambda p: sent.append(p) or "windIO's")
    assert sent == [path] and got == "windIO's"


def test_a_byte_order_mark_goes_to_windio(tmp_path):
    path = tmp_path / "bom.yaml"
    path.write_bytes(b"\xef\xbb\xbfa: 1\n")
    assert load_yaml12(path, lambda p: "windIO's") == "windIO's"
