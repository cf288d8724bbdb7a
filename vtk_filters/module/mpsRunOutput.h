// The files of a run folder (DESIGN.md contract): particles.pvd with one .vtp
// frame per output time (VTK's XML writer), probes.csv, summary.json. Every
// file is written under a temporary name and renamed into place, so a reader
// (or a killed run) never sees half a file; probes.csv grows by whole rows, one
// write() each, and a resumed run cuts it back to the rows of its checkpoint.
#ifndef mpsRunOutput_h
#define mpsRunOutput_h

#include <cstdint>
#include <string>
#include <vector>

#include "mpsFiltersModule.h"
#include "model/case_spec.hpp"
#include "model/particles.hpp"

class MPSFILTERS_EXPORT mpsRunOutput {
 public:
  using FrameList = std::vector<std::pair<double, std::string>>;  // (time, file name) per frame
  // Where the folder stood at a checkpoint: what a resumed run continues from.
  struct Position {
    FrameList frames;
    std::uint64_t probe_bytes = 0;  // length of probes.csv
  };

  // Creates the folder; frames of an earlier run there are removed.
  mpsRunOutput(const std::string& directory, const std::vector<std::string>& probe_columns);
  // Continues the folder from a checkpoint's position: later frames are removed, probes.csv is
  // cut back to its rows then, particles.pvd lists the kept frames (std::runtime_error when the
  // folder lacks what the checkpoint had).
  mpsRunOutput(const std::string& directory, const Position& resume);
  ~mpsRunOutput();
  mpsRunOutput(const mpsRunOutput&) = delete;
  mpsRunOutput& operator=(const mpsRunOutput&) = delete;
  Position CurrentPosition() const { return {this->Frames, this->ProbeBytes}; }
  std::size_t FrameCount() const { return this->Frames.size(); }
  void WriteFrame(const mps::Particles& particles, double time);
  // The point arrays a frame keeps (case option output.fields); all of them until set.
  void SetFields(const std::vector<std::string>& fields) { this->Fields = fields; }
  void WriteProbes(double time, const std::vector<double>& values);
  void WriteText(const std::string& name, const std::string& content) const;
  const std::string& Directory() const { return this->Folder; }

 private:
  void WriteIndex() const;
  void RemoveFramesBut(const FrameList& kept) const;
  void OpenProbes(bool truncate);
  void AppendProbes(const std::string& text);

  std::string Folder;
  FrameList Frames;
  int ProbesFile = -1;  // POSIX descriptor, O_APPEND
  std::uint64_t ProbeBytes = 0;
  std::vector<std::string> Fields = mps::OutputSpec::all_fields();
};

#endif
