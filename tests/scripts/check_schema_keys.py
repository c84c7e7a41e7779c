#!/usr/bin/env python3
"""The readers and the JSON schemas allow the same keys in every YAML object.

The readers' allowed keys are the named tables of lib/load/format_keys.h; the schemas are
spec/schema/workflow.schema.json and world.schema.json. PAIRS below says which schema object
each table describes. For every pair, a key on one side only is reported, naming the object
and the key. Tasks are compared per task type: kTaskKeys plus the type's row of kTaskRoles,
against /definitions/task with the allOf branches whose `if` matches the type.

Also fails when a table is paired with no schema object or used by no reader, and when a
schema object with `properties` is neither reached from a pair nor listed in UNPAIRED. So a
new table or a new schema object has to be added here, which is the point.
"""

import argparse
import json
import os
import re
import sys

# (tables whose union the reader allows, schema, JSON pointer of the object in that schema).
# A pointer's keys are its `properties`, with $ref followed and the branches of allOf, oneOf
# and anyOf added (a key allowed in any branch is allowed).
PAIRS = [
    (["kTopLevelKeys"], "workflow", ""),
    (["kPartKeys"], "workflow", "/definitions/part"),
    # `mesh:` a file name or {file, unit}.
    (["kMeshKeys"], "workflow", "/definitions/part/properties/mesh"),
    (["kCellKeys"], "workflow", "/definitions/cell"),
    (["kToolKeys"], "workflow", "/definitions/cell/properties/tools/additionalProperties"),
    (["kAgentKeys"], "workflow", "/definitions/cell/properties/agents/additionalProperties"),
    (["kWorkSurfaceKeys"], "workflow", "/definitions/cell/properties/table"),
    (["kRobotKeys"], "workflow", "/definitions/robot"),
    (["kPoseKeys"], "workflow", "/definitions/pose"),
    (["kFeatureKeys"], "workflow", "/definitions/feature"),
    (["kArbenchPoseKeys"], "workflow", "/definitions/arbenchPose"),
    (["kArbenchRotationKeys"], "workflow", "/definitions/arbenchPose/properties/rotation"),
    (["kParamDeclKeys"], "workflow", "/definitions/paramDecl"),
    (["kDeriveKeys"], "workflow", "/definitions/paramDecl/properties/derive"),
    # A state's then/else/exit: a state name or {to, calls, configure}.
    (["kTransitionTargetKeys"], "workflow", "/definitions/transitionTarget"),
    (["kTransitionCallKeys"], "workflow",
     "/definitions/transitionTarget/oneOf/1/properties/calls/items"),
    (["kSkillStateKeys"], "workflow", "/definitions/skillState"),
    (["kModelActionKeys"], "workflow", "/definitions/skillState/properties/model_actions/items"),
    # A state's pre- or postcondition: an expression or {condition, outcome, after, description}.
    (["kConditionKeys"], "workflow", "/definitions/stateCondition"),
    (["kSkillKeys"], "workflow", "/definitions/skill"),
    (["kSkillModelKeys"], "workflow", "/definitions/skill/properties/models/additionalProperties"),
    (["kSkillTransitionKeys"], "workflow", "/definitions/skill/properties/transitions/items"),
    (["kAtomicSkillKeys"], "workflow", "/definitions/atomicSkill"),
    (["kProfileKeys"], "workflow", "/definitions/profile"),
    (["kCommandKeys"], "workflow", "/definitions/profile/properties/commands/additionalProperties"),
    (["kCommandArgKeys"], "workflow",
     "/definitions/profile/properties/commands/additionalProperties/properties/args/items"),
    (["kMasterKeys"], "workflow", "/definitions/master"),
    (["kTableKeys"], "workflow", "/definitions/table"),
    (["kCandidateKeys"], "workflow", "/definitions/candidate"),
    (["kInferKeys"], "workflow", "/definitions/candidate/properties/infer"),
    (["kWorkflowNodeKeys"], "workflow", "/definitions/workflowNode"),
    (["kWorkflowKeys"], "workflow", "/definitions/workflow"),
    (["kFlowParamKeys"], "workflow", "/definitions/workflow/properties/params/additionalProperties"),
    (["kFlowModelKeys"], "workflow", "/definitions/workflow/properties/models/additionalProperties"),
    (["kEdgeKeys"], "workflow", "/definitions/workflow/properties/edges/items"),
    (["kRegionKeys"], "workflow", "/definitions/region"),
    # `layout:` values: {area: ...} or {volume: ...}.
    (["kLocationKeys"], "workflow", "/properties/layout/additionalProperties"),
    # A template's location: a region name, {area}, {volume} or a pose (ReadLocation).
    (["kLocationKeys", "kPoseKeys"], "workflow", "/definitions/location"),
    (["kTemplateKeys"], "workflow", "/definitions/template"),
    (["kScheduleKeys"], "workflow", "/definitions/schedule"),
    (["kSyncKeys"], "workflow", "/definitions/schedule/properties/sync/items"),
    (["kWorldKeys"], "world", ""),
    (["kPerceivedKeys"], "world", "/properties/perceived/oneOf/1/additionalProperties"),
    (["kPoseKeys"], "world", "/definitions/pose"),
]

# Compared per task type (see the module docstring), not through PAIRS.
TASK_TABLES = {"kTaskKeys"}
TASK_POINTER = "/definitions/task"

# Schema objects with `properties` that no table describes, and why.
UNPAIRED = {
    # Open mappings: `event` and `kind`, then any number of monitor settings.
    ("workflow", "/definitions/atomicSkill/properties/monitors/items"),
    # Open mappings: `source`, then one key per column the table declares.
    ("workflow", "/definitions/table/properties/rows/additionalProperties"),
}


def load_tables(path):
    """{table name: [keys]} of the plain key tables, and the kTaskRoles rows."""
    with open(path) as f:
        text = f.read()
    tables = {}
    for m in re.finditer(r"inline constexpr const char\* (k\w+)\[\] = \{(.*?)\};", text, re.S):
        tables[m.group(1)] = re.findall(r'"([^"]*)"', m.group(2))
    roles = re.search(r"inline constexpr TaskRoles kTaskRoles\[\] = \{(.*?)\n\};", text, re.S)
    rows = {}
    for m in re.finditer(r"\{model::TaskType::(k\w+),((?:\s*(?:nullptr|\"\w+\"),){4})",
                         roles.group(1)):
        rows[m.group(1)] = re.findall(r'"(\w+)"', m.group(2))
    return tables, rows


def task_type_names(path):
    """{TaskType enumerator: YAML name}, from the table ParseTaskType reads."""
    with open(path) as f:
        return dict(re.findall(r'\{TaskType::(k\w+),\s*"(\w+)"\}', f.read()))


def at(schema, pointer):
    node = schema
    for part in pointer.split("/")[1:]:
        node = node[int(part)] if isinstance(node, list) else node[part]
    return node


def deref(schema, node):
    while isinstance(node, dict) and "$ref" in node:
        node = at(schema, node["$ref"][1:])
    return node


def if_matches(cond, task_type):
    t = cond.get("properties", {}).get("type", {})
    return t.get("const") == task_type or task_type in t.get("enum", [])


def keys_of(schema, node, pointer, reached, task_type=None):
    """The keys \\p node allows; records every object pointer visited in \\p reached."""
    while isinstance(node, dict) and "$ref" in node:
        pointer = node["$ref"][1:]
        node = at(schema, pointer)
    if not isinstance(node, dict):
        return set()
    reached.add(pointer)
    keys = set(node.get("properties", {}))
    for comb in ("allOf", "oneOf", "anyOf"):
        for i, sub in enumerate(node.get(comb, [])):
            sub_pointer = f"{pointer}/{comb}/{i}"
            if isinstance(sub, dict) and "if" in sub:
                reached.add(sub_pointer + "/if")  # a condition, not an object
                if task_type is not None and if_matches(sub["if"], task_type):
                    keys |= keys_of(schema, sub["then"], sub_pointer + "/then", reached, task_type)
                elif task_type is not None:
                    reached.add(sub_pointer + "/then")
                continue
            keys |= keys_of(schema, sub, sub_pointer, reached, task_type)
    return keys


def objects_with_properties(node, pointer=""):
    if isinstance(node, dict):
        if "properties" in node:
            yield pointer
        for k, v in node.items():
            yield from objects_with_properties(v, f"{pointer}/{k}")
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from objects_with_properties(v, f"{pointer}/{i}")


def compare(what, cpp, schema_keys, problems):
    for k in sorted(cpp - schema_keys):
        problems.append(f"{what}: the reader allows {k!r}, the schema does not")
    for k in sorted(schema_keys - cpp):
        problems.append(f"{what}: the schema allows {k!r}, the reader does not")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    args = ap.parse_args()
    tables, roles = load_tables(os.path.join(args.root, "lib/load/format_keys.h"))
    names = task_type_names(os.path.join(args.root, "lib/model/model.cpp"))
    schemas = {}
    for name in ("workflow", "world"):
        with open(os.path.join(args.root, f"spec/schema/{name}.schema.json")) as f:
            schemas[name] = json.load(f)
    problems = []
    reached = {name: set() for name in schemas}

    paired = set(TASK_TABLES)
    for table_names, schema_name, pointer in PAIRS:
        schema = schemas[schema_name]
        cpp = set()
        for t in table_names:
            if t not in tables:
                problems.append(f"PAIRS names {t}, which lib/load/format_keys.h does not define")
                continue
            paired.add(t)
            cpp |= set(tables[t])
        what = f"{'+'.join(table_names)} vs {schema_name}.schema.json#{pointer or '/'}"
        try:
            node = at(schema, pointer)
        except (KeyError, IndexError, ValueError):
            problems.append(f"{what}: the schema has no object there")
            continue
        compare(what, cpp, keys_of(schema, node, pointer, reached[schema_name]), problems)

    # Tasks, one comparison per type.
    schema = schemas["workflow"]
    type_enum = set(deref(schema, at(schema, TASK_POINTER))["properties"]["type"]["enum"])
    for enumerator, name in sorted(names.items(), key=lambda e: e[1]):
        if enumerator not in roles:
            problems.append(f"kTaskRoles has no row for task type {name!r}")
            continue
        if name not in type_enum:
            problems.append(f"{TASK_POINTER}: the schema's type enum lacks task type {name!r}")
        cpp = set(tables["kTaskKeys"]) | set(roles[enumerator])
        schema_keys = keys_of(schema, at(schema, TASK_POINTER), TASK_POINTER, reached["workflow"],
                              task_type=name)
        compare(f"kTaskKeys+kTaskRoles[{name}] vs workflow.schema.json#{TASK_POINTER} "
                f"(type: {name})", cpp, schema_keys, problems)
    for name in sorted(type_enum - set(names.values())):
        problems.append(f"{TASK_POINTER}: the schema's type enum has {name!r}, no reader knows it")

    for t in sorted(set(tables) - paired):
        problems.append(f"{t} (lib/load/format_keys.h) is paired with no schema object in PAIRS")
    sources = ""
    load_dir = os.path.join(args.root, "lib/load")
    for f in sorted(os.listdir(load_dir)):
        if f.endswith(".cpp"):
            with open(os.path.join(load_dir, f)) as fh:
                sources += fh.read()
    for t in sorted(list(tables) + ["kTaskRoles"]):
        if not re.search(rf"\b{t}\b", sources):
            problems.append(f"{t} (lib/load/format_keys.h) is used by no reader in lib/load")

    for schema_name, schema in schemas.items():
        for pointer in objects_with_properties(schema):
            if pointer in reached[schema_name] or (schema_name, pointer) in UNPAIRED:
                continue
            problems.append(f"{schema_name}.schema.json#{pointer} has properties but no table "
                            "in PAIRS describes it (add a pair, or list it in UNPAIRED)")

    for schema_name, pointer in sorted(UNPAIRED):
        if pointer not in set(objects_with_properties(schemas[schema_name])):
            problems.append(f"UNPAIRED lists {schema_name}.schema.json#{pointer}, which is not "
                            "an object with properties (any more)")

    for p in problems:
        print(p)
    print(f"{len(PAIRS)} objects and {len(names)} task types compared; {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
