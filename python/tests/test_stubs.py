"""The type stubs say what the extension has: every public class, method and function of
`gallop._gallop` is in `_gallop.pyi` with the same parameters, nothing is in the stubs that the
extension lacks, and everything public has a docstring."""

import ast
import inspect
import pathlib

from gallop import _gallop

STUBS = pathlib.Path(__file__).resolve().parents[1] / "python" / "gallop" / "_gallop.pyi"


def public(names):
    return {n for n in names if not n.startswith("_")}


def stub_tree():
    tree = ast.parse(STUBS.read_text())
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    functions = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    return classes, functions


def stub_parameters(node):
    args = node.args
    names = [a.arg for a in args.posonlyargs + args.args + args.kwonlyargs]
    return [n for n in names if n != "self"]


def runtime_parameters(obj):
    try:
        signature = inspect.signature(obj)
    except (TypeError, ValueError):
        return None
    return [
        p.name
        for p in signature.parameters.values()
        if p.name != "self" and p.kind not in (p.VAR_KEYWORD, p.VAR_POSITIONAL)
    ]


def test_the_stubs_list_exactly_the_public_names():
    classes, functions = stub_tree()
    runtime = {n for n in public(dir(_gallop)) if callable(getattr(_gallop, n))}
    assert runtime == set(classes) | set(functions)
    for name, node in classes.items():
        cls = getattr(_gallop, name)
        stubbed = {f.name for f in node.body if isinstance(f, ast.FunctionDef)}
        assert public(dir(cls)) == public(stubbed), name


def test_the_stubs_give_the_parameters_of_the_extension():
    classes, functions = stub_tree()
    checked = 0
    for name, node in classes.items():
        cls = getattr(_gallop, name)
        for f in node.body:
            if isinstance(f, ast.FunctionDef) and not f.name.startswith("_"):
                params = runtime_parameters(getattr(cls, f.name))
                if params is not None and not isinstance(inspect.getattr_static(cls, f.name), property):
                    assert stub_parameters(f) == params, f"{name}.{f.name}"
                    checked += 1
    for name, node in functions.items():
        params = runtime_parameters(getattr(_gallop, name))
        if params is not None:
            assert stub_parameters(node) == params, name
            checked += 1
    assert checked >= 15, "most signatures were compared"


def test_everything_public_has_a_docstring():
    for name in public(dir(_gallop)):
        obj = getattr(_gallop, name)
        if inspect.isclass(obj):
            assert obj.__doc__, name
            for member in public(vars(obj)):
                assert getattr(obj, member).__doc__, f"{name}.{member}"
        elif callable(obj):
            assert obj.__doc__, name
