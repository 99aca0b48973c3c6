# Hostile-input regression corpus (written by scripts/gen_hostile_corpus.py; docs/reliability.md).
# Each entry: boresight's arguments ({dir}: this folder, {tmp}: a fresh temporary folder),
# the expected exit code, substrings of the output (stdout and stderr), and what the input did
# before it was fixed.
# Replayed by tests/cli/test_hostile_inputs.cpp.
- name: "sweep-long-number.yaml"
  args: ["campaign", "{dir}/sweep-long-number.yaml", "--dry-run"]
  exit: 2
  output: ["too large for a double", "characters)"]
  before: "a 30 000-digit number: SIGSEGV in std::regex (yaml_json) before; now one linear parser"
- name: "model-deep-nesting.urdf.gz"
  args: ["modes", "{dir}/model-deep-nesting.urdf.gz"]
  exit: 2
  output: ["model-deep-nesting.urdf.gz", "line 2", "nested more than 64 levels"]
  before: "50 000 nested elements: SIGSEGV in TinyXML's recursive parser before; now a pre-scan of the text"
- name: "case-accuracy-1.yaml"
  args: ["run", "{dir}/case-accuracy-1.yaml", "--out", "{tmp}/run"]
  exit: 2
  output: ["case-accuracy-1.yaml", "integrator.accuracy", "in [1e-14, 0.1]"]
  before: "accuracy 1, which the docs allowed: SIGABRT in Simbody's assert(accuracy < 1)"
- name: "sweep-alias-bomb.yaml"
  args: ["campaign", "{dir}/sweep-alias-bomb.yaml", "--dry-run"]
  exit: 2
  output: ["sweep-alias-bomb.yaml", "expands to more than", "alias"]
  before: "a YAML alias bomb (1e9 nodes) under wind: 4.7 GB after 30 s before"
- name: "model-mass-1e308.urdf"
  args: ["modes", "{dir}/model-mass-1e308.urdf"]
  exit: 2
  output: ["{dir}/model-mass-1e308.urdf", "mass", "plausible range"]
  before: "mass 1e308: SimTK exception, exit 1"
- name: "model-mass-subnormal.urdf"
  args: ["modes", "{dir}/model-mass-subnormal.urdf"]
  exit: 2
  output: ["{dir}/model-mass-subnormal.urdf", "link 'a'", "mass", "plausible range [1e-09, 1e+09]"]
  before: "mass 4e-324 (a subnormal): SimTK exception, exit 1"
- name: "model-com-1e19.urdf"
  args: ["modes", "{dir}/model-com-1e19.urdf"]
  exit: 2
  output: ["{dir}/model-com-1e19.urdf", "<origin>", "xyz", "plausible range [-10000, 10000]"]
  before: "centre of mass at 1e19 m"
- name: "model-joint-origin-1e308.urdf"
  args: ["modes", "{dir}/model-joint-origin-1e308.urdf"]
  exit: 2
  output: ["{dir}/model-joint-origin-1e308.urdf", "<origin>", "plausible range"]
  before: "joint origin at 1e308 m"
- name: "model-beam-length-1e308.urdf"
  args: ["modes", "{dir}/model-beam-length-1e308.urdf"]
  exit: 2
  output: ["{dir}/model-beam-length-1e308.urdf", "<length>", "plausible range"]
  before: "beam length 1e308 m: failed eigenproblem, exit 1"
- name: "model-beam-section-1e308.urdf"
  args: ["modes", "{dir}/model-beam-section-1e308.urdf"]
  exit: 2
  output: ["{dir}/model-beam-section-1e308.urdf", "<section>", "area", "plausible range"]
  before: "beam section 1e308 m^2"
- name: "model-zero-dof.urdf"
  args: ["modes", "{dir}/model-zero-dof.urdf"]
  exit: 2
  output: ["model-zero-dof.urdf", "no degrees of freedom"]
  before: "a model in which nothing moves: exit 1"
- name: "case-azimuth-1e308.yaml"
  args: ["run", "{dir}/case-azimuth-1e308.yaml", "--out", "{tmp}/run"]
  exit: 2
  output: ["case-azimuth-1e308.yaml", "pose.azimuth_deg", "[-720, 720]"]
  before: "azimuth 1e308 deg: exit 1"
- name: "case-duration-1e12"
  args: ["run", "{dir}/case-duration-1e12.yaml", "--duration", "1e12", "--out", "{tmp}/run"]
  exit: 2
  output: ["--duration", "(0, 1e+07]"]
  before: "--duration 1e12: bad_alloc, exit 1"
- name: "case-duration-nan"
  args: ["run", "{dir}/case-duration-1e12.yaml", "--duration", "nan", "--out", "{tmp}/run"]
  exit: 2
  output: ["--duration"]
  before: "--duration nan"
- name: "case-duration-1e7-recorded"
  args: ["run", "{dir}/case-duration-1e12.yaml", "--duration", "1e7", "--out", "{tmp}/run"]
  exit: 2
  output: ["--duration", "samples, more than the limit of 2e+07"]
  before: "1e7 s recorded at 200 Hz: 2e9 samples"
- name: "sweep-mapping-key.yaml"
  args: ["campaign", "{dir}/sweep-mapping-key.yaml", "--dry-run"]
  exit: 2
  output: ["sweep-mapping-key.yaml", "a key must be text"]
  before: "a mapping where a key (text) is expected: exit 1"
- name: "sweep-mapping-for-text.yaml"
  args: ["campaign", "{dir}/sweep-mapping-for-text.yaml", "--dry-run"]
  exit: 2
  output: ["model", "expected a text value"]
  before: "a mapping where a string is expected"
- name: "sweep-invalid-utf8.yaml"
  args: ["campaign", "{dir}/sweep-invalid-utf8.yaml", "--dry-run"]
  exit: 2
  output: ["sweep-invalid-utf8.yaml", "line 8", "invalid UTF-8"]
  before: "invalid UTF-8: nlohmann::json type_error, exit 1"
- name: "case-overrides-1e308.yaml"
  args: ["run", "{dir}/case-overrides-1e308.yaml", "--out", "{tmp}/run"]
  exit: 2
  output: ["case-overrides-1e308.yaml: overrides[1]", "link[bus]/inertial/mass@value=1e308", "mini.urdf", "plausible range"]
  before: "an override's bad value named the model file's line, not the case entry"
- name: "model-mass-nan.urdf"
  args: ["modes", "{dir}/model-mass-nan.urdf"]
  exit: 2
  output: ["{dir}/model-mass-nan.urdf", "mass", "'nan' is not a finite number"]
  before: "NaN mass reported as '(got 0)'"
- name: "model-mass-inf.urdf"
  args: ["modes", "{dir}/model-mass-inf.urdf"]
  exit: 2
  output: ["{dir}/model-mass-inf.urdf", "mass", "'inf' is not a finite number"]
  before: "inf mass"
- name: "model-second-robot.urdf"
  args: ["modes", "{dir}/model-second-robot.urdf"]
  exit: 2
  output: ["{dir}/model-second-robot.urdf", "a second root element"]
  before: "a second <robot> ignored"
- name: "model-after-root.urdf"
  args: ["modes", "{dir}/model-after-root.urdf"]
  exit: 2
  output: ["{dir}/model-after-root.urdf", "text after the root element"]
  before: "text after </robot> ignored"
- name: "model-duplicate-mass.urdf"
  args: ["modes", "{dir}/model-duplicate-mass.urdf"]
  exit: 2
  output: ["{dir}/model-duplicate-mass.urdf", "a second <mass>", "it may appear once"]
  before: "a duplicate <mass> accepted (the first used)"
- name: "model-mesh-dotdot.urdf"
  args: ["modes", "{dir}/model-mesh-dotdot.urdf"]
  exit: 2
  output: ["{dir}/model-mesh-dotdot.urdf", "link 'a': mesh", "resolves to /etc/passwd", "outside the model's folder"]
  before: "a mesh path leaving the model's folder tree (../../../../../../../../etc/passwd)"
- name: "model-mesh-absolute.urdf"
  args: ["modes", "{dir}/model-mesh-absolute.urdf"]
  exit: 2
  output: ["{dir}/model-mesh-absolute.urdf", "link 'a': mesh", "resolves to /etc/passwd", "outside the model's folder"]
  before: "a mesh path leaving the model's folder tree (/etc/passwd)"
- name: "model-mesh-file-uri.urdf"
  args: ["modes", "{dir}/model-mesh-file-uri.urdf"]
  exit: 2
  output: ["{dir}/model-mesh-file-uri.urdf", "link 'a': mesh", "resolves to /etc/passwd", "outside the model's folder"]
  before: "a mesh path leaving the model's folder tree (file:///etc/passwd)"
- name: "model-is-a-folder.urdf"
  args: ["modes", "{dir}/model-is-a-folder.urdf"]
  exit: 2
  output: ["model-is-a-folder.urdf", "is a folder, not a file"]
  before: "a directory reported as 'the file is empty'"
- name: "fuzz-sweep-nul-in-quoted-scalar.yaml"
  args: ["campaign", "{dir}/fuzz-sweep-nul-in-quoted-scalar.yaml", "--dry-run"]
  exit: 2
  output: ["fuzz-sweep-nul-in-quoted-scalar.yaml", "line 4", "control character 0x00"]
  before: "fuzz_sweep: a NUL in a quoted scalar became invalid UTF-8 in yaml-cpp; nlohmann::json threw, exit 1"
- name: "sweep-control-escape.yaml"
  args: ["campaign", "{dir}/sweep-control-escape.yaml", "--dry-run"]
  exit: 2
  output: ["sweep-control-escape.yaml", "line 2", "decodes to invalid text (control character 0x01"]
  before: "an escape that decodes to a control character (the text check after the NUL finding)"
