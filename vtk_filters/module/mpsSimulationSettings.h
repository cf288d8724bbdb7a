// The properties of vtkMPSSimulation as an mps::CaseRequest: every property
// becomes the "--set dotted.key=value" string that `mps run` would be given,
// so the pipeline and the command share one way of reading a case.
#ifndef mpsSimulationSettings_h
#define mpsSimulationSettings_h

#include <map>
#include <string>
#include <vector>

#include "io/case_reader.hpp"
#include "mpsFiltersModule.h"

// The drop-down entry (and empty string) that keeps the case file's own choice.
MPSFILTERS_EXPORT extern const char* const mpsKeepCaseChoice;

struct MPSFILTERS_EXPORT mpsSimulationSettings {
  std::string CaseFile;
  std::string Preset;                              // "" or mpsKeepCaseChoice: the case's own
  std::map<std::string, std::string> Choices;      // catalogue category -> name
  double L0 = 0.0;                                 // <= 0: the case's value
  double Dt = 0.0;                                 // <= 0: the case's value
  double EndTime = 0.0;                            // <= 0: the case's value
  // On: time.adaptive with this Courant number (Dt, when set, is its max_dt); off: the case's time stepping.
  bool Adaptive = false;
  double Courant = 0.2;
  std::vector<std::string> Overrides;              // free "dotted.key=value" strings, applied last

  mps::CaseRequest Request() const;
  // Equal keys mean equal requests: the cached simulation is still the one asked for.
  std::string Key() const;
};

// The dotted key of the case file that holds a catalogue category's choice.
MPSFILTERS_EXPORT std::string mpsChoiceKey(const std::string& category);

#endif
