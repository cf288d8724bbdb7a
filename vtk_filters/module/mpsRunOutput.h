// The files of a run folder (DESIGN.md contract): particles.pvd with one .vtp
// frame per output time (VTK's XML writer), probes.csv, summary.json. Every
// file is written under a temporary name and renamed into place, so a reader
// (or a killed run) never sees half a file.
#ifndef mpsRunOutput_h
#define mpsRunOutput_h

#include <fstream>
#include <string>
#include <vector>

#include "mpsFiltersModule.h"
#include "particles.hpp"

class MPSFILTERS_EXPORT mpsRunOutput {
 public:
  // Creates the folder; frames of an earlier run there are removed.
  mpsRunOutput(const std::string& directory, const std::vector<std::string>& probe_columns);
  void WriteFrame(const mps::Particles& particles, double time);
  void WriteProbes(double time, const std::vector<double>& values);
  void WriteText(const std::string& name, const std::string& content) const;
  const std::string& Directory() const { return this->Folder; }

 private:
  void WriteIndex() const;

  std::string Folder;
  std::vector<std::pair<double, std::string>> Frames;
  std::ofstream Probes;
};

#endif
