"""Campaign definitions shared by the Snakefile and the run-file writer.

A campaign (pipelines/campaigns/*.yaml) names the tables per work of adhesion, the materials,
the packing recipe and the indentation settings; `runs(cfg)` expands it into the named
indentation runs of the paper's figures, `packings(cfg)` into the packings they need — one per
w, used for every μs (the paper prepares one packing per w; the relaxation runs without friction,
so the packing does not depend on μs, and the indent's friction springs start at zero) — and
`run_yaml()` / `prepare_yaml()` write complete madem-dem run files for them.
Spots: every run indents by first touch (madem-dem `targeting: first_touch`). Fig. 1b indents the
first-touch spot from the box centre; Figs. 2b and 5 and the radius/velocity sensitivity indent
the particle Fig. 1b landed on (`needs_spot_of`), so one spot and one packing serve every μs;
Fig. 2a and the contact-law sensitivity indent the same random first-touch spots.
Units follow madem-dem's keys (nm, nN, m/s, ns).
"""
import json
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]


def load(path):
    with open(path) as f:
        return yaml.safe_load(f)


def tag(x):
    """0.1 -> '0.1', 7.0 -> '7' (file names)."""
    return f"{float(x):g}"


def packing_name(w):
    return f"w{tag(w)}"


def run_name(w, mu):
    return f"w{tag(w)}_mu{tag(mu)}"


def fig2a_locations(cfg):
    """The Fig. 2a spots: {random: N, seed: S, min_distance_nm: D} or a list of (x, y) in nm."""
    f = cfg["fig2a"]
    if "random" in f:
        return {k: f[k] for k in ("random", "seed", "min_distance_nm") if k in f}
    return [{"x_nm": x, "y_nm": y} for x, y in f["locations_nm"]]


def runs(cfg):
    """name -> run spec {w, mu, indent-section overrides, needs_depth_of} for every figure."""
    ref = cfg["reference"]
    w0, mu0 = ref["w"], ref["mu"]
    base = {"w": w0, "mu": mu0}
    out = {}
    out["fig1b"] = dict(base, indent={"snapshots": {"at_loads_nN": cfg["fig1b"]["snapshot_loads_nN"]}})
    out["fig2a"] = dict(base, indent={"locations": fig2a_locations(cfg)})
    out["fig2b"] = dict(base, indent={"cycles": cfg["fig2b"]["cycles"]}, needs_spot_of="fig1b")
    # Fig. 5: depth-controlled indents to the Fig. 1b maximum depth at the Fig. 1b spot
    for scan, values_key, fixed_key in (("mu_scan", "mu", "w"), ("w_scan", "w", "mu")):
        s = cfg["fig5"][scan]
        for fixed in s[fixed_key]:
            for v in s["values"]:
                w, mu = (fixed, v) if scan == "mu_scan" else (v, fixed)
                out[f"depth_{run_name(w, mu)}"] = {"w": w, "mu": mu, "indent": {}, "needs_depth_of": "fig1b",
                                                   "needs_spot_of": "fig1b"}
    for key, values in cfg["sensitivity"].items():
        if key == "contacts":  # contact-law variants over the Fig. 2a spots
            for name, change in values.items():
                out[f"law_{name}"] = dict(base, indent={"locations": fig2a_locations(cfg)}, contacts=change)
            continue
        for v in values:
            name = sensitivity_run(cfg, key, v)
            if name != "fig1b":
                out[name] = dict(base, indent={key: v}, needs_spot_of="fig1b")
    return out


def sensitivity_run(cfg, key, value):
    """The run of one sensitivity point (`key` radius_nm or velocity_m_per_s); the reference
    value is the Fig. 1b run itself."""
    if float(value) == float(cfg["indent"][key]):
        return "fig1b"
    return f"{key.split('_')[0]}_{tag(value)}"


def packings(cfg):
    """w of every packing the runs need, plus the packing-fraction scan."""
    need = {r["w"] for r in runs(cfg).values()}
    need |= set(cfg["packing_fraction_scan"]["w"])
    return sorted(need)


def table_path(cfg, w):
    """The campaign's table for w (keys as written in the YAML: "7" or 7)."""
    table = cfg["tables"][tag(w)] if tag(w) in cfg["tables"] else cfg["tables"][w]
    return (REPO / table).resolve()


def _common(cfg, w, mu, change=None):
    """The sections shared by prepare and indent runs (absolute paths). Contact laws: Mindlin
    sliding (μs), SDS rolling (μr, k_roll = 20 nN/nm: LAMMPS `rolling sds`, Luding 2008) and
    Marshall twisting (Marshall 2009) — assumptions of this toolchain, not the paper's; `change`
    overrides keys of every contact section (the sensitivity runs)."""
    contact = {"normal": "tabulated", "sliding_friction": mu, "rolling": "sds",
               "rolling_friction": cfg["contacts"]["rolling_friction"], "twisting": "marshall"}
    contact.update(change or {})
    return {
        "version": 1,
        "table": str(table_path(cfg, w)),
        "particles": cfg["materials"]["particles"],
        "substrate": cfg["materials"]["substrate"],
        "indenter": cfg["materials"]["indenter"],
        "contacts": {k: dict(contact) for k in ("particle_particle", "particle_substrate", "particle_indenter")},
        "integration": cfg["integration"],
    }


def prepare_yaml(cfg, w, output):
    """The packing at w, for every μs: relaxed without friction (the friction coefficients in
    the file are the reference μs, unused by the relaxation)."""
    if cfg["packing"].get("relaxation", {}).get("friction", "none") != "none":
        raise ValueError("campaign packing.relaxation.friction must be none: one packing per w serves every μs")
    doc = _common(cfg, w, cfg["reference"]["mu"])
    doc["prepare"] = dict(cfg["packing"], relaxation={"friction": "none"}, output=str(Path(output).resolve()))
    return doc


def max_depth_of(summary_h5):
    import h5py
    with h5py.File(summary_h5, "r") as f:
        return float(f["cycles/max_depth"][0])


def particle_of(summary_h5):
    import h5py
    with h5py.File(summary_h5, "r") as f:
        return int(f.attrs["particle_id"])


def run_yaml(cfg, name, packing, output_dir, depth_source=None, spot_source=None):
    spec = runs(cfg)[name]
    doc = _common(cfg, spec["w"], spec["mu"], spec.get("contacts"))
    indent = dict(cfg["indent"])
    indent.setdefault("targeting", "first_touch")
    indent.update(spec["indent"])
    if spec.get("needs_spot_of"):
        indent["particle_id"] = particle_of(spot_source)
    if spec.get("needs_depth_of"):
        indent["max_depth_nm"] = round(max_depth_of(depth_source), 4)
        indent["max_load_nN"] = cfg["fig5"]["load_ceiling_nN"]
    indent["packing"] = str(Path(packing).resolve())
    indent["output_dir"] = str(Path(output_dir).resolve())
    doc["indent"] = indent
    return doc


def write(doc, path, comment):
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as f:
        f.write(f"# {comment}\n# written by pipelines/workflow/campaign.py; inputs: {json.dumps(doc.get('table'))}\n")
        yaml.safe_dump(doc, f, sort_keys=False)


def figure_inputs(cfg, fig):
    """The runs and packings a figure is drawn from."""
    r = runs(cfg)
    depth_runs = sorted(k for k in r if k.startswith("depth_"))
    law_runs = sorted(k for k in r if k.startswith("law_"))
    table = {
        "fig1b": {"runs": ["fig1b"]},
        "fig2a": {"runs": ["fig2a"]},
        "fig2b": {"runs": ["fig2b"]},
        "fig3": {"runs": ["fig2b"]},
        "fig4": {"runs": ["fig1b"]},
        "fig5": {"runs": depth_runs},
        "packing_fraction": {"packings": list(cfg["packing_fraction_scan"]["w"])},
        "sensitivity": {"runs": sorted({sensitivity_run(cfg, k, v) for k, vs in cfg["sensitivity"].items()
                                        if k != "contacts" for v in vs}) + law_runs + ["fig2a"]},
    }[fig]
    return {"runs": table.get("runs", []), "packings": table.get("packings", [])}


# ------------------------------------------------------------------ validation
def _problems(cfg):
    """Every problem of a campaign, as 'key: message' lines (all at once, before any work)."""
    out = []

    def need(path, kind, check=None, msg=""):
        node = cfg
        for k in path.split("."):
            if not isinstance(node, dict) or k not in node:
                out.append(f"{path}: missing")
                return None
            node = node[k]
        if kind is not None and not isinstance(node, kind) or isinstance(node, bool) and kind is not bool:
            out.append(f"{path}: must be {getattr(kind, '__name__', kind)}, not {type(node).__name__} {node!r}")
            return None
        if check is not None and not check(node):
            out.append(f"{path}: {msg} (got {node!r})")
            return None
        return node

    def path_ok(p):
        return isinstance(p, str) and p != "" and ".." not in Path(p).parts and all(ord(c) >= 0x20 for c in p)

    number = (int, float)
    need("name", str, lambda s: s.replace("_", "").replace("-", "").replace(".", "").isalnum(),
         "letters, digits, '_', '-', '.' only")
    need("out_dir", str, path_ok, "a path without '..' or control characters")
    need("bin_dir", str, path_ok, "a path without '..' or control characters")
    if "threads_per_run" in cfg:
        need("threads_per_run", int, lambda n: 1 <= n <= 256, "1 to 256")
    tables = need("tables", dict, lambda d: len(d) > 0, "at least one w → table")
    for w, t in (tables or {}).items():
        try:
            float(w)
        except (TypeError, ValueError):
            out.append(f"tables.{w}: the key must be a work of adhesion in units of w0")
        if not path_ok(t):
            out.append(f"tables.{w}: a path without '..' or control characters (got {t!r})")
    need("table_specs", str, lambda s: path_ok(s) and "{w}" in s, "a path with {w} and without '..'")
    for section in ("materials", "contacts", "integration", "packing", "indent", "reference", "fig1b", "fig2a", "fig2b",
                    "fig5", "packing_fraction_scan", "sensitivity", "paper"):
        need(section, dict)
    need("packing.count", int, lambda n: n > 0, "> 0")
    need("indent.max_load_nN", number, lambda x: x > 0, "> 0")
    need("indent.velocity_m_per_s", number, lambda x: x > 0, "> 0")
    need("contacts.rolling_friction", number, lambda x: x >= 0, ">= 0")
    need("reference.mu", number, lambda x: x >= 0, ">= 0")
    w_ref = need("reference.w", number)
    if w_ref is not None and tables and tag(w_ref) not in {tag(k) for k in tables if _is_number(k)}:
        out.append(f"reference.w: {w_ref} has no table (tables: {', '.join(map(str, tables))})")
    f2a = cfg.get("fig2a", {})
    if isinstance(f2a, dict):
        if "random" in f2a:
            need("fig2a.random", int, lambda n: 1 <= n <= 10000, "1 to 10000")
        elif "locations_nm" not in f2a:
            out.append("fig2a: give random: N (with seed, min_distance_nm) or locations_nm: [[x, y], ...]")
    need("fig2b.cycles", int, lambda n: n >= 2, ">= 2 (repeated indents)")
    for scan in ("mu_scan", "w_scan"):
        need(f"fig5.{scan}", dict)
    known = {_tag_or(k) for k in (tables or {})}
    for w in list(cfg.get("fig5", {}).get("w_scan", {}).get("values", [])) + list(
            cfg.get("fig5", {}).get("mu_scan", {}).get("w", [])) + list(cfg.get("packing_fraction_scan", {}).get("w", [])):
        if _tag_or(w) not in known:
            out.append(f"fig5/packing_fraction_scan: w = {w} has no table")
    contacts = cfg.get("sensitivity", {}).get("contacts", {})
    if not isinstance(contacts, dict):
        out.append("sensitivity.contacts: a mapping name → contact keys")
    else:
        for name, change in contacts.items():
            if not (isinstance(name, str) and name.replace("_", "").replace(".", "").isalnum()):
                out.append(f"sensitivity.contacts.{name}: a name of letters, digits, '_', '.'")
            if not isinstance(change, dict):
                out.append(f"sensitivity.contacts.{name}: a mapping of contact keys")
    return out


def _is_number(x):
    try:
        float(x)
        return True
    except (TypeError, ValueError):
        return False


def _tag_or(x):
    return tag(x) if _is_number(x) else str(x)


def validate(cfg, source="the campaign"):
    """Raises ValueError listing every problem of the campaign (before the DAG is built)."""
    problems = _problems(cfg)
    if problems:
        raise ValueError(f"{source}: invalid campaign:\n" + "\n".join(f"  {p}" for p in problems))
