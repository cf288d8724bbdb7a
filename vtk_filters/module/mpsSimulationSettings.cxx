#include "mpsSimulationSettings.h"

#include <sstream>

#include "stepping/catalogue.hpp"

const char* const mpsKeepCaseChoice = "(case)";

namespace {

bool keeps_case(const std::string& value) { return value.empty() || value == mpsKeepCaseChoice; }

// 17 digits: the number read back from the override is the number set.
std::string assignment(const std::string& key, double value) {
  std::ostringstream text;
  text.precision(17);
  text << key << "=" << value;
  return text.str();
}

}  // namespace

std::string mpsChoiceKey(const std::string& category) {
  for (const auto& c : mps::catalogue()) {
    if (c.name == category) return c.key;
  }
  return "solver." + category;  // no such category: the case reader refuses the key, naming it
}

mps::CaseRequest mpsSimulationSettings::Request() const {
  mps::CaseRequest request;
  request.path = this->CaseFile;
  if (!keeps_case(this->Preset)) request.preset = this->Preset;
  for (const auto& [category, name] : this->Choices) {
    if (!keeps_case(name)) request.overrides.push_back(mpsChoiceKey(category) + "=" + name);
  }
  if (this->L0 > 0.0) request.overrides.push_back(assignment("l0", this->L0));
  if (this->Dt > 0.0) request.overrides.push_back(assignment("time.dt", this->Dt));
  if (this->EndTime > 0.0) request.overrides.push_back(assignment("time.end", this->EndTime));
  if (this->Adaptive) {
    // The case reader checks the Courant number (0 < C <= 1) like every other value.
    request.overrides.push_back(assignment("time.adaptive.courant", this->Courant));
    if (this->Dt > 0.0) request.overrides.push_back(assignment("time.adaptive.max_dt", this->Dt));
  }
  request.overrides.insert(request.overrides.end(), this->Overrides.begin(), this->Overrides.end());
  return request;
}

std::string mpsSimulationSettings::Key() const {
  const mps::CaseRequest request = this->Request();
  std::string key = request.path + '\n' + request.preset;
  for (const auto& o : request.overrides) key += '\n' + o;
  return key;
}
