"""Compare generated text files as text and numbers: the words exactly, each number to
the precision it was printed with (a library or CPU change may move the last bits of a
float, and so the last printed digit, but nothing else)."""

from __future__ import annotations

import json
import math
import re

NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
JSON_RTOL = 1e-9


def printed_unit(token: str) -> float:
    """One unit in the last printed digit of a computed ``token`` ('1.25e-3' -> 1e-5).

    A short integer ('40') is a count or a grid value, exact: 0.  A long run of
    digits (6 or more) is the fraction of a decimal-comma number ('0,04127349515'
    splits into '0' and '04127349515'), computed: 1.
    """
    mantissa, _, exponent = token.lower().partition("e")
    if not exponent and "." not in mantissa and len(mantissa.lstrip("+-")) < 6:
        return 0.0
    decimals = len(mantissa.partition(".")[2])
    return 10.0 ** (int(exponent or 0) - decimals)


def text_differences(made: str, kept: str, *, most: int = 5) -> list[str]:
    """Where ``made`` and ``kept`` differ beyond a last printed digit; [] when they agree."""
    words_made, words_kept = NUMBER.split(made), NUMBER.split(kept)
    if words_made != words_kept:
        at = next(i for i, (a, b) in enumerate(zip(words_made + [None], words_kept + [None]))
                  if a != b)
        return [f"text differs at word {at}: {words_made[at:at + 1]} != {words_kept[at:at + 1]}"]
    found = []
    for a, b in zip(NUMBER.findall(made), NUMBER.findall(kept)):
        if abs(float(a) - float(b)) > 1.01 * max(printed_unit(a), printed_unit(b)):
            found.append(f"{a} != {b}")
            if len(found) == most:
                break
    return found


def json_differences(made, kept, where: str = "") -> list[str]:
    """Where two parsed JSON values differ: structure and strings exactly, numbers to
    a relative 1e-9."""
    if isinstance(made, dict) and isinstance(kept, dict):
        if made.keys() != kept.keys():
            return [f"{where}: keys {sorted(made.keys() ^ kept.keys())} differ"]
        return [d for k in made for d in json_differences(made[k], kept[k], f"{where}/{k}")]
    if isinstance(made, list) and isinstance(kept, list):
        if len(made) != len(kept):
            return [f"{where}: {len(made)} items != {len(kept)}"]
        return [d for i, (a, b) in enumerate(zip(made, kept))
                for d in json_differences(a, b, f"{where}[{i}]")]
    numbers = (int, float)
    if (isinstance(made, numbers) and isinstance(kept, numbers)
            and not isinstance(made, bool) and not isinstance(kept, bool)):
        if math.isclose(made, kept, rel_tol=JSON_RTOL, abs_tol=0.0) or made == kept:
            return []
        return [f"{where}: {made!r} != {kept!r}"]
    return [] if made == kept else [f"{where}: {made!r} != {kept!r}"]


def file_differences(made_path, kept_path) -> list[str]:
    """Differences between a regenerated file and the committed one (JSON parsed)."""
    made, kept = made_path.read_text(encoding="utf-8"), kept_path.read_text(encoding="utf-8")
    if made_path.suffix == ".json":
        return json_differences(json.loads(made), json.loads(kept))
    return text_differences(made, kept)
