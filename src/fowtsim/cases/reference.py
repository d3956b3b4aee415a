"""The case-file reference, generated from the schema itself (every key with its type,
default, bounds and description), so the documentation cannot drift from the code."""

from __future__ import annotations

from fowtsim.cases.schema import FixedTurbineCase, FloatingTurbineCase, PlatformCase
from fowtsim.cases.sweep import Sweep

_BOUNDS = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}


def _type(prop: dict) -> str:
    if "enum" in prop:
        return " \\| ".join(f"`{v}`" for v in prop["enum"])
    if "const" in prop:
        return f"`{prop['const']}`"
    if "anyOf" in prop:
        return " or ".join(_type(p) for p in prop["anyOf"] if p.get("type") != "null")
    if prop.get("type") == "number":
        return "quantity"
    return prop.get("type", "object")


def _rows(schema: dict, defs: dict, prefix: str = "") -> list[tuple[str, str, str, str]]:
    rows = []
    required = set(schema.get("required", ()))
    for name, prop in schema.get("properties", {}).items():
        ref = prop.get("$ref") or next((p.get("$ref") for p in prop.get("allOf", []) if "$ref" in p), None)
        if ref:
            rows.extend(_rows(defs[ref.split("/")[-1]], defs, f"{prefix}{name}."))
            continue
        default = "required" if name in required else f"`{prop.get('default')!r}`"
        text = prop.get("description", "")
        bounds = ", ".join(f"{sym} {prop[k]}" for k, sym in _BOUNDS.items() if k in prop)
        if bounds:
            text = f"{text} ({bounds})".strip()
        rows.append((f"{prefix}{name}", _type(prop), default, text))
    return rows


def case_reference() -> str:
    """Markdown tables of the case kinds."""
    parts = ["# Case file reference", "",
             "Generated from `fowtsim.cases.schema` by `fowtsim.cases.reference.case_reference()`;",
             "`tests/cases/test_reference.py` checks that this file is current. A *quantity* is a",
             "number in SI units (deg for angles) or a string with a unit: `\"1 h\"`, `\"8.5 m\"`,",
             "`\"2 MN\"`, `\"0.5 rad\"`. Unknown keys are errors.", ""]
    for title, model in (("Platform case (`kind: platform`, the default)", PlatformCase),
                         ("Bottom-fixed turbine case (`kind: fixed-turbine`)", FixedTurbineCase),
                         ("Floating turbine case (`kind: floating-turbine`)", FloatingTurbineCase),
                         ("Sweep file (`kind: sweep`, `fowtsim sweep`)", Sweep)):
        schema = model.model_json_schema(by_alias=True)
        parts += [f"## {title}", "", "| key | type | default | meaning |", "| --- | --- | --- | --- |"]
        for key, typ, default, text in _rows(schema, schema.get("$defs", {})):
            parts.append(f"| `{key}` | {typ} | {default} | {text} |")
        parts.append("")
    return "\n".join(parts)


if __name__ == "__main__":  # pragma: no cover
    print(case_reference())
