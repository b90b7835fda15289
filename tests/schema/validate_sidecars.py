#!/usr/bin/python3
"""Validates JSON files against a JSON Schema: sidecars (docs/sidecar.schema.json), baked key
tracks (docs/key-track.schema.json). Debian's python3-jsonschema.

usage: validate_sidecars.py SCHEMA FILE...   exit 0 when every file validates, 1 otherwise.
"""
import json
import sys

import jsonschema


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        schema = json.load(f)
    validator = jsonschema.Draft202012Validator(schema)
    failed = 0
    for name in argv[2:]:
        with open(name, encoding="utf-8") as f:
            document = json.load(f)
        errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
        for e in errors:
            pointer = "/" + "/".join(str(p) for p in e.absolute_path)
            print(f"{name}: {pointer}: {e.message}", file=sys.stderr)
        failed += bool(errors)
    print(f"{len(argv) - 2 - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
