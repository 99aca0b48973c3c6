#!/usr/bin/env python3
"""Write the hostile-input regression corpus, tests/data/hostile/.

Each input that once crashed, hung, blew up memory, exited 1 ("internal
error") or was silently accepted (issue 19, docs/reliability.md) becomes a
file here plus an entry in corpus.yaml: the command line, the expected exit
code and substrings of the message. tests/cli/test_hostile_inputs.cpp
replays them. Large inputs are written gzip-compressed (*.urdf.gz is a
model format) or generated small enough to commit. Deterministic output:
rerunning the script rewrites the same bytes.
"""
import gzip
import os
import sys

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "hostile")
MINI = "../../../models/mini/mini.urdf"  # relative to HERE

entries = []


def write(name, text, mode="w"):
    path = os.path.join(HERE, name)
    if name.endswith(".gz"):
        data = text.encode() if isinstance(text, str) else text
        with open(path, "wb") as f:  # mtime 0: the same bytes on every run
            with gzip.GzipFile(fileobj=f, mode="wb", mtime=0, filename="") as g:
                g.write(data)
    elif isinstance(text, bytes):
        with open(path, "wb") as f:
            f.write(text)
    else:
        with open(path, "w") as f:
            f.write(text)


def entry(name, args, exit_code, expect, note):
    entries.append((name, args, exit_code, expect, note))


INERTIAL = '<inertial><mass value="{m}"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>'


def robot(body, name="hostile"):
    return '<robot name="%s" xmlns:bs="https://boresight.dev/urdf">\n%s\n</robot>\n' % (name, body)


def two_links(mass="10", origin="0 0 1", com="0 0 0", extra_link=""):
    return robot(
        '<link name="base"/>\n'
        '<link name="a"><inertial><origin xyz="%s"/><mass value="%s"/>'
        '<inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>%s</link>\n'
        '<joint name="j" type="continuous"><parent link="base"/><child link="a"/>'
        '<origin xyz="%s"/><axis xyz="0 0 1"/></joint>' % (com, mass, extra_link, origin))


def model(name, text, expect, note):
    write(name, text)
    entry(name, ["modes", "{dir}/" + name], 2, ["{dir}/" + name] + expect, note)


# --- crashes -------------------------------------------------------------------------
digits = "1" * 30000
write("sweep-long-number.yaml",
      "campaign: long-number\nbase:\n  model: %s\n  type: tracking\n  pose: {azimuth_deg: 0, elevation_deg: 45}\n"
      "  duration_s: 1\naxes:\n  pose.elevation_deg: [30, %s]\n" % (MINI, digits))
entry("sweep-long-number.yaml", ["campaign", "{dir}/sweep-long-number.yaml", "--dry-run"], 2,
      ["too large for a double", "characters)"],
      "a 30 000-digit number: SIGSEGV in std::regex (yaml_json) before; now one linear parser")

depth = 50000
write("model-deep-nesting.urdf.gz", robot('<link name="base">' + "<x>" * depth + "</x>" * depth + "</link>"))
entry("model-deep-nesting.urdf.gz", ["modes", "{dir}/model-deep-nesting.urdf.gz"], 2,
      ["model-deep-nesting.urdf.gz", "line 2", "nested more than 64 levels"],
      "50 000 nested elements: SIGSEGV in TinyXML's recursive parser before; now a pre-scan of the text")

write("case-accuracy-1.yaml",
      "model: %s\npose: {azimuth_deg: 0, elevation_deg: 45}\nduration_s: 1\nintegrator: {accuracy: 1}\n" % MINI)
entry("case-accuracy-1.yaml", ["run", "{dir}/case-accuracy-1.yaml", "--out", "{tmp}/run"], 2,
      ["case-accuracy-1.yaml", "integrator.accuracy", "in [1e-14, 0.1]"],
      "accuracy 1, which the docs allowed: SIGABRT in Simbody's assert(accuracy < 1)")

# --- unbounded memory ------------------------------------------------------------------
bomb = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
for i in range(1, 9):
    bomb.append("a%d: &a%d [%s]" % (i, i, ", ".join(["*a%d" % (i - 1)] * 10)))
write("sweep-alias-bomb.yaml",
      "campaign: bomb\nbase:\n  model: %s\n  type: tracking\n  pose: {azimuth_deg: 0, elevation_deg: 45}\n"
      "  duration_s: 1\n  wind:\n    source: synthetic\n    speed_ms: 5\n    lol:\n%s\naxes:\n  pose.elevation_deg: [30, 40]\n"
      % (MINI, "\n".join("      " + b for b in bomb)))
entry("sweep-alias-bomb.yaml", ["campaign", "{dir}/sweep-alias-bomb.yaml", "--dry-run"], 2,
      ["sweep-alias-bomb.yaml", "expands to more than", "alias"],
      "a YAML alias bomb (1e9 nodes) under wind: 4.7 GB after 30 s before")

# --- exit 1 for bad input -------------------------------------------------------------------
model("model-mass-1e308.urdf", two_links(mass="1e308"), ["mass", "plausible range"],
      "mass 1e308: SimTK exception, exit 1")
model("model-mass-subnormal.urdf", two_links(mass="4e-324"), ["link 'a'", "mass", "plausible range [1e-09, 1e+09]"],
      "mass 4e-324 (a subnormal): SimTK exception, exit 1")
model("model-com-1e19.urdf", two_links(com="1e19 0 0"), ["<origin>", "xyz", "plausible range [-10000, 10000]"],
      "centre of mass at 1e19 m")
model("model-joint-origin-1e308.urdf", two_links(origin="1e308 0 0"), ["<origin>", "plausible range"],
      "joint origin at 1e308 m")
beam = ('<bs:beam name="b" parent="base" segments="2"><length value="%s"/><section area="%s" iy="1e-4" iz="1e-4" '
        'j="2e-4"/><material young="2e11" shear="8e10" density="7850"/></bs:beam>')
model("model-beam-length-1e308.urdf", robot('<link name="base"/>\n' + beam % ("1e308", "0.01")),
      ["<length>", "plausible range"], "beam length 1e308 m: failed eigenproblem, exit 1")
model("model-beam-section-1e308.urdf", robot('<link name="base"/>\n' + beam % ("3", "1e308")),
      ["<section>", "area", "plausible range"], "beam section 1e308 m^2")
write("model-zero-dof.urdf", robot('<link name="base"/>\n<link name="a">%s</link>\n'
                                   '<joint name="j" type="fixed"><parent link="base"/><child link="a"/></joint>'
                                   % INERTIAL.format(m=10)))
entry("model-zero-dof.urdf", ["modes", "{dir}/model-zero-dof.urdf"], 2,
      ["model-zero-dof.urdf", "no degrees of freedom"], "a model in which nothing moves: exit 1")
write("case-azimuth-1e308.yaml", "model: %s\npose: {azimuth_deg: 1e308, elevation_deg: 45}\nduration_s: 1\n" % MINI)
entry("case-azimuth-1e308.yaml", ["run", "{dir}/case-azimuth-1e308.yaml", "--out", "{tmp}/run"], 2,
      ["case-azimuth-1e308.yaml", "pose.azimuth_deg", "[-720, 720]"], "azimuth 1e308 deg: exit 1")
write("case-duration-1e12.yaml", "model: %s\npose: {azimuth_deg: 0, elevation_deg: 45}\nduration_s: 1\n" % MINI)
entry("case-duration-1e12", ["run", "{dir}/case-duration-1e12.yaml", "--duration", "1e12", "--out", "{tmp}/run"], 2,
      ["--duration", "(0, 1e+07]"], "--duration 1e12: bad_alloc, exit 1")
entry("case-duration-nan", ["run", "{dir}/case-duration-1e12.yaml", "--duration", "nan", "--out", "{tmp}/run"], 2,
      ["--duration"], "--duration nan")
entry("case-duration-1e7-recorded", ["run", "{dir}/case-duration-1e12.yaml", "--duration", "1e7", "--out", "{tmp}/run"],
      2, ["--duration", "samples, more than the limit of 2e+07"], "1e7 s recorded at 200 Hz: 2e9 samples")
write("sweep-mapping-key.yaml",
      "campaign: mapping-key\nbase:\n  model: %s\n  pose: {azimuth_deg: 0, elevation_deg: 45}\n  duration_s: 1\n"
      "axes:\n  ? {a: 1}\n  : [1, 2]\n" % MINI)
entry("sweep-mapping-key.yaml", ["campaign", "{dir}/sweep-mapping-key.yaml", "--dry-run"], 2,
      ["sweep-mapping-key.yaml", "a key must be text"], "a mapping where a key (text) is expected: exit 1")
write("sweep-mapping-for-text.yaml",
      "campaign: mapping-for-text\nbase:\n  model: {file: %s}\n  pose: {azimuth_deg: 0, elevation_deg: 45}\n"
      "  duration_s: 1\naxes:\n  pose.elevation_deg: [30, 40]\n" % MINI)
entry("sweep-mapping-for-text.yaml", ["campaign", "{dir}/sweep-mapping-for-text.yaml", "--dry-run"], 2,
      ["model", "expected a text value"], "a mapping where a string is expected")
write("sweep-invalid-utf8.yaml",
      b"campaign: utf8\nbase:\n  model: " + MINI.encode() + b"\n  pose: {azimuth_deg: 0, elevation_deg: 45}\n"
      b"  duration_s: 1\naxes:\n  pose.elevation_deg: [30, 40]\ndescription: \"caf\xe9 \xff\"\n")
entry("sweep-invalid-utf8.yaml", ["campaign", "{dir}/sweep-invalid-utf8.yaml", "--dry-run"], 2,
      ["sweep-invalid-utf8.yaml", "line 8", "invalid UTF-8"], "invalid UTF-8: nlohmann::json type_error, exit 1")
write("case-overrides-1e308.yaml",
      "model: %s\npose: {azimuth_deg: 0, elevation_deg: 45}\nduration_s: 1\n"
      "overrides:\n  - \"link[bus]/inertial/mass@value=2e3\"\n  - \"link[bus]/inertial/mass@value=1e308\"\n" % MINI)
entry("case-overrides-1e308.yaml", ["run", "{dir}/case-overrides-1e308.yaml", "--out", "{tmp}/run"], 2,
      ["case-overrides-1e308.yaml: overrides[1]", "link[bus]/inertial/mass@value=1e308", "mini.urdf",
       "plausible range"], "an override's bad value named the model file's line, not the case entry")

# --- wrong or silent ---------------------------------------------------------------------------
model("model-mass-nan.urdf", two_links(mass="nan"), ["mass", "'nan' is not a finite number"],
      "NaN mass reported as '(got 0)'")
model("model-mass-inf.urdf", two_links(mass="inf"), ["mass", "'inf' is not a finite number"], "inf mass")
model("model-second-robot.urdf", two_links() + '<robot name="again"><link name="x"/></robot>\n',
      ["a second root element"], "a second <robot> ignored")
model("model-after-root.urdf", two_links() + "trailing text\n", ["text after the root element"],
      "text after </robot> ignored")
model("model-duplicate-mass.urdf",
      two_links().replace('<mass value="10"/>', '<mass value="10"/><mass value="20"/>'),
      ["a second <mass>", "it may appear once"], "a duplicate <mass> accepted (the first used)")
for n, uri in [("model-mesh-dotdot.urdf", "../../../../../../../../etc/passwd"),
               ("model-mesh-absolute.urdf", "/etc/passwd"),
               ("model-mesh-file-uri.urdf", "file:///etc/passwd")]:
    model(n, two_links(extra_link='<visual><geometry><mesh filename="%s"/></geometry></visual>' % uri),
          ["link 'a': mesh", "resolves to /etc/passwd", "outside the model's folder"],
          "a mesh path leaving the model's folder tree (%s)" % uri)
os.makedirs(os.path.join(HERE, "model-is-a-folder.urdf"), exist_ok=True)
write("model-is-a-folder.urdf/README", "A folder named like a model file: refused as 'is a folder'.\n")
entry("model-is-a-folder.urdf", ["modes", "{dir}/model-is-a-folder.urdf"], 2,
      ["model-is-a-folder.urdf", "is a folder, not a file"], "a directory reported as 'the file is empty'")

# --- found by the fuzz targets (docs/reliability.md) --------------------------------------
# Reproducers the fuzzers found are committed verbatim beside this script's output.
if os.path.exists(os.path.join(HERE, "fuzz-sweep-nul-in-quoted-scalar.yaml")):
    entry("fuzz-sweep-nul-in-quoted-scalar.yaml",
          ["campaign", "{dir}/fuzz-sweep-nul-in-quoted-scalar.yaml", "--dry-run"], 2,
          ["fuzz-sweep-nul-in-quoted-scalar.yaml", "line 4", "control character 0x00"],
          "fuzz_sweep: a NUL in a quoted scalar became invalid UTF-8 in yaml-cpp; nlohmann::json threw, exit 1")
write("sweep-control-escape.yaml",
      "campaign: control\ndescription: \"\\x01\"\nbase:\n  model: %s\n  pose: {azimuth_deg: 0, elevation_deg: 45}\n"
      "  duration_s: 1\naxes:\n  pose.elevation_deg: [30, 40]\n" % MINI)
entry("sweep-control-escape.yaml", ["campaign", "{dir}/sweep-control-escape.yaml", "--dry-run"], 2,
      ["sweep-control-escape.yaml", "line 2", "decodes to invalid text (control character 0x01"],
      "an escape that decodes to a control character (the text check after the NUL finding)")

# --- the manifest -----------------------------------------------------------------------------
def q(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


with open(os.path.join(HERE, "corpus.yaml"), "w") as f:
    f.write("# Hostile-input regression corpus (written by scripts/gen_hostile_corpus.py; docs/reliability.md).\n"
            "# Each entry: boresight's arguments ({dir}: this folder, {tmp}: a fresh temporary folder),\n"
            "# the expected exit code, substrings of the output (stdout and stderr), and what the input did\n"
            "# before it was fixed.\n"
            "# Replayed by tests/cli/test_hostile_inputs.cpp.\n")
    for name, args, code, expect, note in entries:
        f.write("- name: %s\n  args: [%s]\n  exit: %d\n  output: [%s]\n  before: %s\n"
                % (q(name), ", ".join(q(a) for a in args), code, ", ".join(q(e) for e in expect), q(note)))
print("%d entries in %s" % (len(entries), os.path.relpath(HERE)), file=sys.stderr)
