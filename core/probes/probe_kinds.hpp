// The kinds of probe, written once: the case reader's choices (probes[].kind), the VTK probe
// filter's and the plugin's drop-down all iterate over probe_kinds().
#pragma once
#include <string>
#include <vector>

#include "model/case_spec.hpp"

namespace mps {

struct ProbeKindEntry {
  ProbeKind kind;
  std::string name;   // as the case file and the filter spell it
  std::string reads;  // what its probes.csv column holds, for messages and docs
};

const std::vector<ProbeKindEntry>& probe_kinds();
std::vector<std::string> probe_kind_names();
// The entry of a name of probe_kind_names(); nullptr for any other.
const ProbeKindEntry* find_probe_kind(const std::string& name);

}  // namespace mps
