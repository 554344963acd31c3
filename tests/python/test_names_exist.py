"""Every FMI variable name the project mentions exists in the variable table: names in
backticks (rustdoc, Markdown, docstrings) and in string literals (error and log messages) of
the Rust sources, the docs and the toolkit. A name with a placeholder segment (`<axle>`,
`{ax}`, `{}`, `[i]`) must match some variable; a name that is a group (`susp.front.`) must
start some variable."""
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SOURCES = ["src/**/*.rs", "crates/*/src/**/*.rs", "docs/*.md", "README.md", "python/chassis_toolkit/**/*.py"]
QUOTED = re.compile(r"`([^`\n]+)`|\"((?:[^\"\\\n]|\\.)*)\"")
SEGMENT = r"(?:[A-Za-z0-9]+|<\w+>|\{\w*\})(?:\[(?:\d+|\w|\{\w*\})\])?"
FILE_SUFFIXES = (".json", ".csv", ".tir", ".md", ".py", ".rs", ".png", ".toml", ".xml", ".so", ".fmu")


def _candidates(text, groups):
    name = re.compile(r"(?<![\w./$-])((?:%s)(?:\.%s)+)(?![\w(])" % ("|".join(map(re.escape, groups)), SEGMENT))
    for quoted in QUOTED.finditer(text):
        inner = quoted.group(1) if quoted.group(1) is not None else quoted.group(2)
        for m in name.finditer(inner):
            n = m.group(1)
            if not n.endswith(FILE_SUFFIXES):
                yield n


def _matcher(n):
    out = []
    for part in re.split(r"(<\w+>|\{\w*\}|\[\w\])", n):
        if re.fullmatch(r"<\w+>|\{\w*\}", part):
            out.append(r"[A-Za-z0-9]+")
        elif re.fullmatch(r"\[\w\]", part):
            out.append(r"\[\d+\]")
        else:
            out.append(re.escape(part))
    # An array is named by its base too (`tableForce` for `tableForce[1]`...).
    return re.compile("".join(out) + r"(\[\d+\])?(\..*)?$")


def unknown_names(names, files, group_names=None):
    """The mentions in `files` of names whose first segment is a group of `group_names`
    (default `names`) that are not in `names`. `der(x)` names are checked through their
    `x`, which is a variable itself."""
    groups = sorted({n.split(".")[0] for n in (group_names or names) if "." in n and "(" not in n})
    bad = {}
    for f in files:
        for k, line in enumerate(f.read_text().splitlines(), 1):
            for n in _candidates(line, groups):
                if n in names or any(_matcher(n).match(x) for x in names):
                    continue
                # The stem of names built by concatenation (`monitor.afterStart.maxAbs` +
                # `Ay`): some variable continues it with a capital.
                if any(x.startswith(n) and x[len(n):][:1].isupper() for x in names):
                    continue
                bad.setdefault(n, []).append(f"{f.relative_to(ROOT)}:{k}")
    return bad


def test_every_mentioned_variable_exists(variables):
    from fmpy import read_model_description
    files = [p for pattern in SOURCES for p in sorted(ROOT.glob(pattern))]
    assert len(files) > 50
    # The controller FMUs' variables too: the docs and the toolkit name them beside Chassis's.
    names = set(variables)
    for xml in sorted((ROOT / "modelDescription").glob("*.xml")):
        names |= {v.name for v in read_model_description(str(xml)).modelVariables}
    # Mentions are looked for in Chassis's groups (the controllers' `path.`, `esc.` would
    # catch Python attributes); a mention may name a variable of any of the FMUs.
    bad = unknown_names(names, files, set(variables))
    assert not bad, "names that are not variables: " + "; ".join(f"{n} ({', '.join(w[:3])})" for n, w in sorted(bad.items()))


def test_the_check_finds_a_drifted_name(tmp_path):
    f = tmp_path / "x.rs"
    f.write_text('/// See [`body.beta`] and `susp.<axle>.track`.\nlet m = format!("tyre.{axle}.law is {x}; body.roll");\n')
    import test_names_exist as t
    old, t.ROOT = t.ROOT, tmp_path
    try:
        bad = unknown_names({"body.sideslip", "susp.front.track", "tyre.front.law", "body.roll"}, [f])
    finally:
        t.ROOT = old
    assert list(bad) == ["body.beta"]
