"""The Namer: fresh names are unique, never a user's or a reserved name, and exactly the names
the original retry-from-1 scheme gave (the goldens depend on them), at linear cost."""

from __future__ import annotations

import random

from bandlimit.back.glsl import Namer
from bandlimit.back.glsl.keywords import is_reserved
from bandlimit.back.glsl.namer import sanitize


class _RetryFromOne:
    """The scheme the Namer replaced: `hint`, `hint_1`, `hint_2`, ... probed from the start."""

    def __init__(self, reserved: list[str]) -> None:
        self.taken = set(reserved)
        self.temp = 0

    def fresh(self, hint: str | None) -> str:
        base = sanitize(hint) if hint else None
        if base is None:
            while f"_t{self.temp}" in self.taken:
                self.temp += 1
            name, self.temp = f"_t{self.temp}", self.temp + 1
        else:
            name, k = base, 1
            while name in self.taken or is_reserved(name):
                name, k = f"{base}_{k}", k + 1
        self.taken.add(name)
        return name


def test_one_hint_many_times_gives_distinct_suffixes() -> None:
    namer = Namer()
    names = [namer.fresh("s") for _ in range(3000)]
    assert names[:3] == ["s", "s_1", "s_2"] and names[-1] == "s_2999"
    assert len(set(names)) == len(names) and all(namer.is_taken(n) for n in names)


def test_user_and_reserved_names_are_skipped() -> None:
    namer = Namer(["s_2", "u_scale"])
    assert [namer.fresh("s") for _ in range(4)] == ["s", "s_1", "s_3", "s_4"]
    assert namer.fresh("u_scale") == "u_scale_1"
    namer.reserve("s_5")  # reserved after the counter passed s_4
    assert namer.fresh("s") == "s_6"
    assert namer.fresh("texture") == "texture_1"  # a built-in function
    assert namer.fresh("gl_x").startswith("v_")  # a reserved prefix
    assert namer.fresh("s_1") == "s_1_1"  # a hint that is someone's suffixed name


def test_a_scope_continues_its_parents_counters_and_keeps_its_own() -> None:
    outer = Namer(["iTime"])
    assert [outer.fresh("d") for _ in range(2)] == ["d", "d_1"]
    inner = outer.scope()
    assert inner.fresh("d") == "d_2" and inner.fresh("iTime") == "iTime_1"
    assert not outer.is_taken("d_2") and outer.fresh("d") == "d_2"


def test_same_names_as_the_retry_from_one_scheme() -> None:
    rng = random.Random(7)
    hints = ["s", "p", "p_1", "col", "texture", "_t0", "", "s_3", "x__y", "2d", "bl_w", None]
    for trial in range(20):
        reserved = rng.sample(["s_1", "p_2", "col", "_t1", "s_3_1", "iTime"], k=trial % 5)
        namer, reference = Namer(reserved), _RetryFromOne(reserved)
        for _ in range(400):
            if rng.random() < 0.05:
                name = f"s_{rng.randrange(60)}"
                namer.reserve(name)
                reference.taken.add(name)
                continue
            hint = rng.choice(hints)
            assert namer.fresh(hint) == reference.fresh(hint)


def test_a_hint_whose_suffixes_are_all_reserved_gets_a_prefix() -> None:
    """`bl_1`, `bl_2`, … all carry the helpers' reserved `bl_` prefix: the second `bl` must
    not search them forever."""
    namer = Namer()
    assert [namer.fresh("bl"), namer.fresh("bl"), namer.fresh("bl")] == ["bl", "v_bl", "v_bl_1"]
    assert namer.fresh("gl") == "gl" and namer.fresh("gl") == "v_gl"
