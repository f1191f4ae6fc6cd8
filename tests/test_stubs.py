"""The hand-written stubs of rotkit._rotkit name exactly what the compiled module has,
with the same parameter names (stubtest's check, without mypy)."""

import ast
import inspect
from pathlib import Path

import rotkit._rotkit as ext

STUB = Path(ext.__file__).with_name("_rotkit.pyi") if Path(ext.__file__).with_name("_rotkit.pyi").exists() else Path(__file__).parents[1] / "python" / "rotkit" / "_rotkit.pyi"


def stub_functions():
    tree = ast.parse(STUB.read_text())
    funcs = {n.name: [a.arg for a in n.args.args] for n in tree.body if isinstance(n, ast.FunctionDef)}
    names = {t.target.id for t in tree.body if isinstance(t, ast.AnnAssign)}
    return funcs, names


def stub_classes():
    return {n.name for n in ast.parse(STUB.read_text()).body if isinstance(n, ast.ClassDef)}


def test_every_compiled_function_and_class_has_a_stub_and_back():
    funcs, constants = stub_functions()
    public = [n for n in dir(ext) if not n.startswith("__")]
    compiled = {n for n in public if callable(getattr(ext, n)) and not isinstance(getattr(ext, n), type)}
    assert compiled == set(funcs), (compiled ^ set(funcs))
    assert {n for n in public if isinstance(getattr(ext, n), type)} == stub_classes()
    assert {n for n in dir(ext) if n.isupper()} == constants


def test_stub_parameter_names_match():
    funcs, _ = stub_functions()
    for name, params in funcs.items():
        sig = inspect.signature(getattr(ext, name))
        assert list(sig.parameters) == params, name
