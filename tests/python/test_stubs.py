# The type stubs beside the module (biped9.pyi) name what the module has: every public function
# and class, and each class's public members, no more and no fewer. Check and Transition are
# the stubs' TypedDicts of Run.checks' and Run.transitions' items, not the module's.
import ast
import os

import biped9

STUB_ONLY = {"Vector", "Array", "PathLike", "Check", "Transition"}


def stub_names():
    tree = ast.parse(open(os.path.join(os.path.dirname(biped9.__file__), "biped9.pyi")).read())
    names = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            members = {n.name for n in getattr(node, "body", []) if isinstance(n, ast.FunctionDef)}
            names[node.name] = members - {"__init__"}
        elif isinstance(node, ast.Assign):
            names[node.targets[0].id] = set()
    return names


def test_the_stubs_name_the_modules_functions_classes_and_members():
    stubs = stub_names()
    public = {n for n in dir(biped9) if not n.startswith("_")}
    assert set(stubs) - STUB_ONLY == public
    for name in public:
        item = getattr(biped9, name)
        if isinstance(item, type) and not issubclass(item, Exception):
            members = {n for n in dir(item) if not n.startswith("_")}
            assert stubs[name] == members, name
