"""YAML 1.2 files (windIO's) read by libyaml, the C parser of PyYAML, where that gives the
very document that windIO's own reader gives.

windIO reads its files with ruamel in pure Python (``windIO.yaml._get_YAML`` asks for
``pure=True``), YAML 1.2: 1.29 s for the IEA 15 MW VolturnUS-S file and 0.48 s for
windIO's turbine schema on the host of 2026-12-22, where libyaml takes 0.16 and 0.03 s.
libyaml alone is not a replacement: PyYAML resolves plain scalars by YAML 1.1, so
``maximum: 1e+10`` in windIO's schema would be the string '1e+10' (1.1 floats need a dot)
and ``yes``, ``on``, ``0755`` or ``1:30`` would change type.

So the scalars' types here are ruamel's own: every plain scalar is resolved by ruamel's
resolver for YAML 1.2 (``ruamel.yaml.resolver.VersionedResolver``), and the values are
made as ruamel's safe constructor makes them for 1.2. Whatever this does not reproduce
exactly is handed to ``fallback`` (windIO's reader) whole: a ``%YAML`` directive, a byte
order mark or bytes that are not UTF-8, a document libyaml rejects, a tag other than
str, int, float, bool, null, seq and map (windIO's ``!include``, timestamps, binary,
sets), and a mapping that repeats a key or its merge key ``<<`` (ruamel refuses those).
Merge keys are PyYAML's, which merges as ruamel does. Malformed
files therefore give windIO's (ruamel's) errors, as before.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml
from ruamel.yaml import nodes as _ruamel_nodes
from ruamel.yaml.resolver import VersionedResolver

_TAG = "tag:yaml.org,2002:"
_RESOLVER_12 = VersionedResolver(version=(1, 2))
_RUAMEL_KIND = {yaml.ScalarNode: _ruamel_nodes.ScalarNode, yaml.SequenceNode: _ruamel_nodes.SequenceNode,
                yaml.MappingNode: _ruamel_nodes.MappingNode}


class _NotExact(Exception):
    """The document holds something that only the fallback reads exactly."""


class _Loader(yaml.CSafeLoader):
    """libyaml's parser and composer, ruamel's YAML 1.2 resolver, ruamel's 1.2 values."""

    def resolve(self, kind, value, implicit):
        return str(_RESOLVER_12.resolve(_RUAMEL_KIND[kind], value, implicit))

    def construct_mapping(self, node, deep=False):
        # PyYAML merges "<<" as ruamel does (the merged pairs first, the node's own win,
        # the same order of keys); ruamel refuses a second "<<" in one mapping, and a key
        # given twice where nothing is merged
        merges = sum(key.tag == _TAG + "merge" for key, _ in node.value)
        if merges > 1:
            raise _NotExact
        mapping = super().construct_mapping(node, deep)
        if not merges and len(mapping) != len(node.value):
            raise _NotExact
        return mapping

    def construct_yaml_int(self, node):
        # ruamel.yaml.constructor.SafeConstructor.construct_yaml_int for version (1, 2)
        text = self.construct_scalar(node).replace("_", "")
        sign = -1 if text[0] == "-" else 1
        if text[0] in "+-":
            text = text[1:]
        for prefix, base in (("0b", 2), ("0x", 16), ("0o", 8)):
            if text.startswith(prefix):
                return sign * int(text[2:], base)
        return sign * int(text)

    def construct_yaml_float(self, node):
        # ruamel.yaml.constructor.SafeConstructor.construct_yaml_float for version (1, 2)
        text = self.construct_scalar(node).replace("_", "").lower()
        sign = -1 if text[0] == "-" else 1
        if text[0] in "+-":
            text = text[1:]
        if text == ".inf":
            return sign * float("inf")
        if text == ".nan":
            return float("nan")
        return sign * float(text)

    def not_exact(self, node):
        raise _NotExact


_Loader.yaml_constructors = {_TAG + name: getattr(_Loader, method) for name, method in (
    ("null", "construct_yaml_null"), ("bool", "construct_yaml_bool"), ("int", "construct_yaml_int"),
    ("float", "construct_yaml_float"), ("str", "construct_yaml_str"), ("seq", "construct_yaml_seq"),
    ("map", "construct_yaml_map"))}
_Loader.yaml_constructors[None] = _Loader.not_exact  # every other tag


def load_yaml12(path: Path, fallback: Callable[[Path], Any]) -> Any:
    """The single YAML 1.2 document of ``path`` as ruamel's safe loader gives it, read by
    libyaml; ``fallback(path)`` where that could differ (module docstring)."""
    raw = path.read_bytes()
    if raw[:2] in (b"\xff\xfe", b"\xfe\xff") or raw[:3] == b"\xef\xbb\xbf" or b"%YAML" in raw:
        return fallback(path)
    try:
        text = raw.decode("utf-8")
        return yaml.load(text, Loader=_Loader)  # noqa: S506 - a safe loader
    except (UnicodeDecodeError, yaml.YAMLError, _NotExact):
        return fallback(path)
