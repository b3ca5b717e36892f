"""Values of every Python type, for the fuzz-style tests: what a careless or hostile caller could
give as any key's value or any argument. Not a test file itself (no test_ prefix)."""
import decimal
import fractions
import pathlib

import numpy


class FloatRaises:
    """A number whose conversion fails."""

    def __float__(self):
        raise RuntimeError("no float")


class IndexRaises:
    def __index__(self):
        raise ArithmeticError("no index")


class HugeIndex:
    def __index__(self):
        return 10**30


class BoolRaises:
    def __bool__(self):
        raise RuntimeError("no truth")


class PathOf:
    """An os.PathLike; its __fspath__ may return anything."""

    def __init__(self, path):
        self.path = path

    def __fspath__(self):
        return self.path


class Opaque:
    pass


def recursive_list():
    x = []
    x.append(x)
    return x


def recursive_dict():
    x = {}
    x["a"] = x
    return x


def self_holding_array():
    a = numpy.empty((), dtype=object)
    a[()] = a
    return a


def values():
    """A fresh list of every kind of value each call (a call must not see another's changes)."""
    return [
        # None and bool
        None, True, False, numpy.bool_(True),
        # int: small, at the edges of C's types, huge, negative, too long to print
        0, 1, -1, 2, 7, 1024, 1025, 2**31, 2**63, 2**64, -(2**70), 10**400, 10**5000,
        # float: zeros, ordinary, tiny, huge, inf, nan
        0.0, -0.0, 0.7, 7.0, 2.65, 1e-300, 5e-324, 1e308, -1e308, float("inf"), float("-inf"), float("nan"),
        # str: empty, numbers as text, names of things, non-ASCII, NUL, lone surrogates, long
        "", "7", "1e3", "mixed", "best", "omega", "u", "corner_loop", "semi_continuous", "é", "\x00", "a\x00b",
        "\udcff", "\ud800", "x\udcffy", "\x1b[31m", "a" * 5000,
        # paths
        "scenarios/paper/mixed.yaml", "scenarios", "scenarios/paper/mixed.yaml\x00", pathlib.Path("scenarios/paper/mixed.yaml"),
        PathOf("scenarios/paper/mixed.yaml"), PathOf(b"scenarios/paper/mixed.yaml"), PathOf(3), b"scenarios/paper/mixed.yaml",
        # bytes and other buffers
        b"", b"7", b"\xff", bytearray(b"7"), memoryview(b"7"),
        # containers
        [], [1, 2], [0.7], ["x"], [[0, 0], [10, 0], [10, 10]], [[0, 0]], [None], (), (1.5, 2.5), {}, {"a": 1}, {1: 2},
        {(1, 2): 3}, {None: 1}, {"from": 1, "to": 3, "step": 1}, set(), frozenset({1}), range(3), recursive_list(),
        recursive_dict(),
        # other numbers
        1j, complex(float("nan"), 0), decimal.Decimal("1.5"), decimal.Decimal("nan"), fractions.Fraction(1, 3),
        fractions.Fraction(10**400, 1),
        # NumPy: scalars of every kind, 0-d arrays, arrays of every kind and shape
        numpy.float64(2.5), numpy.float32(0.7), numpy.float16(7), numpy.longdouble(7), numpy.int8(-1), numpy.uint64(2**64 - 1),
        numpy.int64(7), numpy.complex128(1), numpy.datetime64(5, "ns"), numpy.timedelta64(5, "s"), numpy.str_("mixed"),
        numpy.bytes_(b"x"), numpy.float64("nan"), numpy.array(7.0), numpy.array(7), numpy.array(True), numpy.array("mixed"),
        numpy.array([1.0, 2.0]), numpy.array([1, 2]), numpy.array([[0.0, 0.0], [50.0, 0.0], [50.0, 200.0], [0.0, 200.0]]),
        numpy.zeros((1000, 2)), numpy.array([]), numpy.zeros((0, 2)), numpy.array([1j]), numpy.array([b"x"]),
        numpy.array(["a", "b"]), numpy.array([None, 1], dtype=object), numpy.array([numpy.datetime64(1, "D")]),
        numpy.zeros((2, 2, 2, 2, 2, 2, 2, 2)), numpy.zeros(3, dtype=[("a", "f8")]), numpy.ma.masked_array([1.0, 2.0], [0, 1]),
        self_holding_array(),
        # objects
        object(), Opaque(), FloatRaises(), IndexRaises(), HugeIndex(), BoolRaises(), Opaque, int, len, lambda: 1, ...,
        ValueError("x"), iter([1]),
    ]
