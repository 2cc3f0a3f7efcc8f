"""Writes the fixed corpus of mutated lookup tables under tests/data/table_corpus/ (seeded, so the
same files come out every time): small valid tables in five layouts, each mutated in ways a user
or a tool gets a table wrong, and cases.tsv saying what each file must give:

    name  kind  expect  line

expect: "error" (a ValueError / std::invalid_argument whose message starts with
"<path>:<line>:"; line "-" when the mutation does not fix the line), "warn" (the table loads
with a warning naming <path>:<line>), "load" (it loads without a warning) or "either" (it loads,
or fails with a message naming a line). The C++ test tests/cpp/gimbal/test_table_corpus.cpp and
the Python fuzz suite tests/python/test_fuzz.py read the same files.

Usage: python scripts/make_table_corpus.py   (rewrites the folder)
"""
from __future__ import annotations

import random
import shutil
from pathlib import Path

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "table_corpus"
SEED = 17
REPEATS = 3

M1 = [0.0, 2.0, 4.0, 6.0]
M2 = [0.0, 2.0, 4.0, 6.0, 8.0]


def tip(a: float, b: float) -> float:
    return round(24.67 - 0.4 * a + 0.05 * b, 2)


def tilt(a: float, b: float) -> float:
    return round(0.5 * b - 0.03 * a, 2)


def num(x: float) -> str:
    return f"{x:g}"


# Layouts: (name, header or None, delimiter, line end, byte-order mark, motor 2 outer loop)
LAYOUTS = [
    ("comma", "motor1_deg,motor2_deg,tip_deg,tilt_deg", ",", "\n", False, False),
    ("space", None, "  ", "\n", False, False),
    ("semicolon", "m1 [deg];m2 [deg];tip [deg];tilt [deg]", ";", "\r\n", False, False),
    ("bom", "M1,M2,G1,G2", ",", "\n", True, False),
    ("outer2", "theta1,theta2,psi,phi", ",", "\n", False, True),
]


def base(layout) -> tuple[list[str], int, str, str, bool]:
    """Lines of a valid table, the index of its first data line, delimiter, line end, BOM."""
    _, header, delim, eol, bom, outer2 = layout
    lines = ["# synthetic two-motor table for the fuzz corpus"]
    if header:
        lines.append(header)
    first = len(lines)
    pairs = [(a, b) for b in M2 for a in M1] if outer2 else [(a, b) for a in M1 for b in M2]
    for a, b in pairs:
        lines.append(delim.join(num(v) for v in (a, b, tip(a, b), tilt(a, b))))
    return lines, first, delim, eol, bom


def fields(line: str, delim: str) -> list[str]:
    return line.split() if delim.strip() == "" else line.split(delim)


def join(f: list[str], delim: str) -> str:
    return delim.join(f)


def mutate(kind: str, lines: list[str], first: int, delim: str, rng: random.Random):
    """Mutated lines (or raw bytes) and (expect, 1-based line or None)."""
    data = list(range(first, len(lines)))
    k = rng.choice(data[1:-1])
    f = fields(lines[k], delim)
    line_no = k + 1
    if kind == "identity":
        return lines, ("load", None)
    if kind == "latin1":
        pos = rng.randrange(len(lines[k]) + 1)
        return lines[:k] + [lines[k][:pos] + "\udce9" + lines[k][pos:]] + lines[k + 1:], (
            "error", line_no)
    if kind == "not_number":
        f[rng.randrange(4)] = rng.choice(["abc", "1..2", "--3", "0x1A", "1e", ".", "+", "12a"])
    elif kind == "nonfinite":
        f[rng.randrange(4)] = rng.choice(["nan", "inf", "-inf", "infinity", "NaN", "-nan"])
    elif kind == "overflow":
        f[rng.randrange(4)] = rng.choice(["1e999", "-1e400", "2e308"])
    elif kind == "dropped_decimal":
        f[2] = f[2].replace(".", "")
        if abs(float(f[2])) <= 180:
            f[2] = str(int(float(f[2]) * 100))
    elif kind == "empty_field":
        if delim.strip() == "":
            del f[rng.randrange(4)]
        else:
            f[rng.randrange(4)] = ""
    elif kind == "extra_field":
        f.append(rng.choice(["0", "1.5", "x"]))
    elif kind == "missing_field":
        del f[rng.randrange(4)]
    elif kind == "control_char":
        c = rng.randrange(4)
        pos = rng.randrange(len(f[c]) + 1)
        f[c] = f[c][:pos] + rng.choice(["\x00", "\x01", "\x1b", "\x7f"]) + f[c][pos:]
    elif kind == "long_line":
        f = f + ["0"] * 1200
    elif kind == "duplicate_row":
        return lines[:k + 1] + [lines[k]] + lines[k + 1:], ("warn", line_no + 1)
    elif kind == "conflict_row":
        g = list(f)
        g[2] = num(float(g[2]) + 1.0)
        return lines[:k + 1] + [join(g, delim)] + lines[k + 1:], ("error", line_no + 1)
    elif kind == "jump":
        f[2] = num(float(f[2]) + 90.0)
        return lines[:k] + [join(f, delim)] + lines[k + 1:], ("warn", line_no)
    elif kind == "delete_row":
        return lines[:k] + lines[k + 1:], ("error", None)
    elif kind == "swap_rows":
        return lines[:k] + [lines[k + 1], lines[k]] + lines[k + 2:], ("error", None)
    elif kind == "comments":
        out = []
        for i, line in enumerate(lines):
            out.append(line + ("  # note" if i >= first and rng.random() < 0.5 else ""))
            if rng.random() < 0.3:
                out.append(rng.choice(["", "   ", "# comment", "\t"]))
        return out, ("load", None)
    elif kind == "plus_sign":
        out = [line if i < first else join(["+" + v for v in fields(line, delim)], delim)
               for i, line in enumerate(lines)]
        return out, ("load", None)
    elif kind in ("truncate", "garbage", "utf16", "bad_header"):
        return lines, (kind, None)  # handled on the text
    else:
        raise ValueError(kind)
    return lines[:k] + [join(f, delim)] + lines[k + 1:], ("error", line_no)


KINDS = ["identity", "latin1", "not_number", "nonfinite", "overflow", "dropped_decimal",
         "empty_field", "extra_field", "missing_field", "control_char", "long_line",
         "duplicate_row", "conflict_row", "jump", "delete_row", "swap_rows", "comments",
         "plus_sign", "truncate", "garbage", "utf16", "bad_header"]


def encode(lines: list[str], eol: str, bom: bool) -> bytes:
    text = eol.join(lines) + eol
    data = text.encode("utf-8", "surrogateescape")
    return (b"\xef\xbb\xbf" if bom else b"") + data


def main() -> None:
    rng = random.Random(SEED)
    if OUT.exists():
        shutil.rmtree(OUT)
    OUT.mkdir(parents=True)
    rows = ["name\tkind\texpect\tline"]
    n = 0
    for kind in KINDS:
        for layout in LAYOUTS:
            for rep in range(REPEATS):
                lines, first, delim, eol, bom = base(layout)
                if kind == "bad_header" and first == 1:
                    continue  # no header to break
                mutated, (expect, line) = mutate(kind, lines, first, delim, rng)
                data = encode(mutated, eol, bom)
                if expect == "truncate":
                    data = data[:rng.randrange(1, len(data))]
                    expect = "either"
                elif expect == "garbage":
                    junk = "".join(rng.choice("0123456789.,;+-eE \t#x\"'") for _ in range(
                        rng.randrange(1, 12)))
                    pos = rng.randrange(len(data))
                    data = data[:pos] + junk.encode() + data[pos:]
                    expect = "either"
                elif expect == "utf16":
                    data = (eol.join(mutated) + eol).encode("utf-16")
                    expect, line = "error", 1
                elif expect == "bad_header":
                    h = fields(mutated[first - 1], delim)
                    h[rng.randrange(4)] = rng.choice(["foo", "angle", "deg", "x1"])
                    mutated = mutated[:first - 1] + [join(h, delim)] + mutated[first:]
                    data = encode(mutated, eol, bom)
                    expect, line = "error", first
                name = f"{n:03d}_{kind}_{layout[0]}.csv"
                (OUT / name).write_bytes(data)
                rows.append(f"{name}\t{kind}\t{expect}\t{line if line else '-'}")
                n += 1
    (OUT / "cases.tsv").write_text("\n".join(rows) + "\n", encoding="ascii")
    print(f"{n} cases written to {OUT}")


if __name__ == "__main__":
    main()
