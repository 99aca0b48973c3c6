#pragma once
// Model file -> ModelSpec. Standard URDF elements are parsed by urdfdom; the
// bs: extension elements (beam, compliance, closure, drive, encoder, optics)
// are read from the same document with TinyXML. See docs/model-format.md.
#include <string>
#include <vector>

#include "src/model/spec.hpp"

namespace boresight::model {

enum class MissingMeshPolicy {
    Error,  // a visual whose mesh file is missing is an error (default)
    Warn,   // drop the visual and print a warning (third-party URDFs)
    Skip    // drop the visual silently
};

/// One what-if override of an attribute in the model file, applied to the XML
/// before parsing: `ELEMENT[NAME]/CHILD/...@ATTRIBUTE=VALUE`, e.g.
/// `bs:beam[leg_*]/section@area=0.05` or `link[bus]/inertial/mass@value=2e6`.
/// NAME may use * and ? wildcards; every match is changed; no match is an error.
/// `PATH*=FACTOR` scales the attribute's number(s) instead (sensitivities):
/// every matched attribute must hold a number.
struct Override {
    std::string path;   // ELEMENT[NAME]/...@ATTRIBUTE
    std::string value;
    std::string origin;  // where it was written ("case.yaml: overrides[0]", "--set"), for messages
    bool scale = false;  // PATH*=FACTOR: value is the factor
    double factor = 1;
};

/// Parse "PATH=VALUE" or "PATH*=FACTOR" (FACTOR a finite decimal number);
/// throws InputError naming `origin` if malformed.
Override parseOverride(const std::string& text, const std::string& origin);

enum class InertiaCheck {
    Strict,  // non-physical inertia (triangle inequality) is an error (default)
    Warn     // accept it with a warning (some published URDFs have such links)
};

struct ParseOptions {
    MissingMeshPolicy missingMeshes = MissingMeshPolicy::Error;
    InertiaCheck inertia = InertiaCheck::Strict;
    std::vector<Override> overrides;
};

/// Environment variable listing extra folders (':'-separated) that a model may
/// reference meshes and data files in, besides its own folder tree (shared
/// mesh libraries); package:// URIs are also looked up there. Documented in
/// docs/model-format.md and docs/reliability.md.
inline constexpr const char* kExtraModelFoldersVariable = "BORESIGHT_EXTRA_MODEL_FOLDERS";

/// The folders of BORESIGHT_EXTRA_MODEL_FOLDERS, resolved (symlinks
/// followed); empty if it is unset. Throws InputError naming the variable and
/// the entry if an entry is not a folder.
std::vector<std::string> allowedModelFileFolders();

/// Read, parse and validate a model file. Throws InputError (file, element,
/// reason) for any invalid content.
ModelSpec loadModelSpec(const std::string& path, const ParseOptions& options = {});

/// The one model loader: read a model file with what-if overrides given as
/// "PATH=VALUE" texts (parseOverride). `origin` names where the overrides come
/// from in messages (a case file's `overrides:` entry, `--set`). Other options
/// (mesh policy, inertia check) from `options`; its own overrides are applied
/// first.
ModelSpec loadModel(const std::string& path, const std::vector<std::string>& overrides = {},
                    const std::string& origin = "--set", ParseOptions options = {});

/// Same from text; `label` names the document in messages and `baseDir`
/// resolves relative mesh paths.
ModelSpec loadModelSpecFromString(const std::string& xml, const std::string& label,
                                  const std::string& baseDir, const ParseOptions& options = {});

/// Check a parsed spec (masses, inertias, beams, references, drives). Called by
/// the load functions; exposed for specs built in code.
void validateSpec(const ModelSpec& spec, InertiaCheck inertia = InertiaCheck::Strict);

}  // namespace boresight::model
