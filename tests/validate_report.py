"""Validates hexdom JSON reports against their schemas (docs/schemas/, JSON Schema draft 7) with Debian's
python3-jsonschema: `validate_report.py SCHEMA_DIR REPORT...`; a report that is a list (hexdom compare --format json)
has each element validated as a mesh report. Prints one line per report; exits 1 on the first that fails."""
import json
import os
import sys

import jsonschema

schema_dir = os.path.abspath(sys.argv[1])
for path in sys.argv[2:]:
    with open(path) as f:
        report = json.load(f)
    for item in report if isinstance(report, list) else [report]:
        name = item.get("schema", "?")
        with open(os.path.join(schema_dir, name + ".schema.json")) as f:
            schema = json.load(f)
        resolver = jsonschema.RefResolver(base_uri="file://" + schema_dir + "/", referrer=schema)
        try:
            jsonschema.Draft7Validator(schema, resolver=resolver).validate(item)
        except jsonschema.ValidationError as e:
            print(f"{path}: {name}: {e.message} at {'/'.join(str(p) for p in e.absolute_path)}")
            sys.exit(1)
        print(f"{path}: {name}: valid")
