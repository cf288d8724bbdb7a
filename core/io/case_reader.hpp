// Reads a case file (JSON) into a CaseSpec, after applying a preset and the
// command line's --set overrides. Every problem is an InputError naming the
// file, the dotted key, the value and what is allowed.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/case_spec.hpp"

namespace mps {

struct CaseRequest {
  std::string path;                    // the case file
  std::string preset;                  // "" keeps the case's own choice
  std::vector<std::string> overrides;  // "dotted.key=value"
};

// The case file's JSON, refused (InputError) when oversized, too deeply nested or not JSON.
nlohmann::json load_case_json(const std::string& path);
// The same for bytes already in memory (the fuzz target); `source` names them in messages.
nlohmann::json parse_case_text(const std::string& text, const std::string& source);
// The case as JSON after the preset and overrides: what was run, for the record.
nlohmann::json resolve_case_json(const CaseRequest& request);
CaseSpec parse_case(const nlohmann::json& document, const std::string& source);
CaseSpec read_case(const CaseRequest& request);

}  // namespace mps
