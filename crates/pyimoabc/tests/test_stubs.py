"""The stub `_pyimoabc.pyi` is true: every public name (and class member) in it exists in
the extension module, and the other way round."""

import ast
import inspect
from pathlib import Path

import pyimoabc
from pyimoabc import _pyimoabc

STUB = Path(pyimoabc.__file__).with_name("_pyimoabc.pyi")


def public(name: str) -> bool:
    return not name.startswith("_") or name == "__version__"


def stub_tree():
    return ast.parse(STUB.read_text())


def stub_names():
    names = {}
    for node in stub_tree().body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    members.add(item.target.id)
            names[node.name] = {m for m in members if public(m)}
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            names[node.name] = None
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = None
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    names[t.id] = None
    return {k: v for k, v in names.items() if public(k)}


def test_py_typed_and_stub_are_shipped():
    assert STUB.is_file()
    assert STUB.with_name("py.typed").is_file()


def test_stub_names_match_the_module():
    stub = stub_names()
    module = {n for n in dir(_pyimoabc) if public(n)}
    assert set(stub) == module, (
        f"in the stub only: {sorted(set(stub) - module)}; in the module only: {sorted(module - set(stub))}"
    )


def test_stub_class_members_match():
    for name, members in stub_names().items():
        obj = getattr(_pyimoabc, name)
        if not isinstance(obj, type):
            assert members is None, name
            continue
        actual = {m for m in vars(obj) if public(m)}
        assert members == actual, (
            f"{name}: in the stub only: {sorted(members - actual)}; in the module only: {sorted(actual - members)}"
        )


def test_stub_function_parameters_match():
    for node in stub_tree().body:
        if isinstance(node, ast.FunctionDef):
            sig = inspect.signature(getattr(_pyimoabc, node.name))
            stub_params = [a.arg for a in node.args.posonlyargs + node.args.args + node.args.kwonlyargs]
            assert stub_params == list(sig.parameters), node.name
        if isinstance(node, ast.ClassDef):
            cls = getattr(_pyimoabc, node.name)
            for item in node.body:
                if not isinstance(item, ast.FunctionDef) or item.name.startswith("_"):
                    continue
                if not callable(getattr(cls, item.name)):
                    continue
                try:
                    sig = inspect.signature(getattr(cls, item.name))
                except (TypeError, ValueError):
                    continue
                stub_params = [a.arg for a in item.args.posonlyargs + item.args.args + item.args.kwonlyargs]
                params = list(sig.parameters)
                if stub_params and stub_params[0] == "self" and (not params or params[0] != "self"):
                    stub_params = stub_params[1:]
                assert stub_params == params, f"{node.name}.{item.name}: {stub_params} != {params}"


def test_init_exports_exist():
    for name in pyimoabc.__all__:
        assert hasattr(pyimoabc, name), name
