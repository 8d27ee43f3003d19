"""The type stubs say what the module has: every function and class of `_core.pyi`
exists, with the parameters the extension takes."""

import ast
import inspect
import pathlib

import scorelife
from scorelife import _core

STUBS = pathlib.Path(scorelife.__file__).with_name("_core.pyi")


def stub_parameters(node: ast.FunctionDef) -> list[str]:
    args = node.args
    names = [a.arg for a in args.posonlyargs + args.args + args.kwonlyargs]
    return [n for n in names if n not in ("self", "cls")]


def test_every_stubbed_function_has_the_stubs_parameters():
    tree = ast.parse(STUBS.read_text())
    functions = [n for n in tree.body if isinstance(n, ast.FunctionDef)]
    assert {f.name for f in functions} >= {"curve", "episode", "basin", "sweep"}
    for node in functions:
        runtime = getattr(_core, node.name)
        assert list(inspect.signature(runtime).parameters) == stub_parameters(node), node.name


def test_every_stubbed_class_and_method_exists():
    tree = ast.parse(STUBS.read_text())
    classes = [n for n in tree.body if isinstance(n, ast.ClassDef)]
    assert {c.name for c in classes} == {"Params", "Controller"}
    for node in classes:
        runtime = getattr(_core, node.name)
        for item in node.body:
            if isinstance(item, ast.FunctionDef) and not item.name.startswith("__"):
                assert callable(getattr(runtime, item.name)), (node.name, item.name)
    assert set(scorelife.__all__) <= set(dir(scorelife))
