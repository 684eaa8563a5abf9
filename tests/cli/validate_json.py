#!/usr/bin/env python3
"""Validates arsurf's JSON documents against docs/arsurf.schema.json with Debian's python3-jsonschema.

usage: validate_json.py SCHEMA DOCUMENT...   exit 0 when every document is valid, 1 (naming each error) when not,
77 when python3-jsonschema is not installed (the test then skips, saying so).
"""
import json
import sys

try:
    import jsonschema
except ImportError:
    print("python3-jsonschema is not installed (scripts/install-deps installs it)", file=sys.stderr)
    sys.exit(77)


def main():
    with open(sys.argv[1], encoding="utf-8") as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)  # the schema itself is a valid 2020-12 schema
    validator = jsonschema.Draft202012Validator(schema)
    bad = 0
    for name in sys.argv[2:]:
        try:
            with open(name, encoding="utf-8") as f:
                doc = json.load(f)
        except ValueError as e:
            bad += 1
            print(f"{name}: not JSON: {e}", file=sys.stderr)
            continue
        for error in validator.iter_errors(doc):
            bad += 1
            where = "/".join(str(p) for p in error.absolute_path)
            print(f"{name}: /{where}: {error.message}", file=sys.stderr)
    sys.exit(1 if bad else 0)


main()
