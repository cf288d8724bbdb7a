#include "mpsRunOutput.h"

#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "mpsParticlePolyData.h"

namespace fs = std::filesystem;

namespace {
void rename_into_place(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) throw std::runtime_error("cannot write " + to.string() + ": " + ec.message());
}
}  // namespace

mpsRunOutput::mpsRunOutput(const std::string& directory, const std::vector<std::string>& probe_columns)
    : Folder(directory) {
  std::error_code ec;
  fs::create_directories(this->Folder, ec);
  if (ec || !fs::is_directory(this->Folder)) {
    throw std::runtime_error("cannot create the output folder " + this->Folder + ": " + ec.message());
  }
  this->RemoveFramesBut({});
  this->OpenProbes(true);
  std::string header = "time";
  for (const auto& c : probe_columns) header += "," + c;
  this->AppendProbes(header + "\n");
}

mpsRunOutput::mpsRunOutput(const std::string& directory, const Position& resume)
    : Folder(directory), Frames(resume.frames) {
  std::error_code ec;
  for (const auto& [time, file] : this->Frames) {
    if (!fs::is_regular_file(fs::path(this->Folder) / file)) {
      throw std::runtime_error("cannot resume in " + this->Folder + ": its frame " + file + " is missing");
    }
  }
  // Frames written after the checkpoint belong to the part of the run that is done again.
  this->RemoveFramesBut(this->Frames);
  const fs::path probes = fs::path(this->Folder) / "probes.csv";
  const auto size = fs::file_size(probes, ec);
  if (ec || size < resume.probe_bytes) {
    throw std::runtime_error("cannot resume in " + this->Folder + ": probes.csv is missing or shorter than at the checkpoint");
  }
  fs::resize_file(probes, resume.probe_bytes, ec);
  if (ec) throw std::runtime_error("cannot write " + probes.string() + ": " + ec.message());
  this->OpenProbes(false);
  this->ProbeBytes = resume.probe_bytes;
  this->WriteIndex();
}

void mpsRunOutput::RemoveFramesBut(const FrameList& kept) const {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(this->Folder)) {
    const std::string name = entry.path().filename().string();
    const bool frame = name.rfind("particles_", 0) == 0 && entry.path().extension() == ".vtp";
    const bool keep = std::any_of(kept.begin(), kept.end(), [&](const auto& f) { return f.second == name; });
    if (frame && !keep) fs::remove(entry.path(), ec);
  }
}

mpsRunOutput::~mpsRunOutput() {
  if (this->ProbesFile >= 0) ::close(this->ProbesFile);
}

void mpsRunOutput::OpenProbes(bool truncate) {
  const fs::path probes = fs::path(this->Folder) / "probes.csv";
  this->ProbesFile = ::open(probes.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (truncate ? O_TRUNC : 0), 0644);
  if (this->ProbesFile < 0) throw std::runtime_error("cannot write " + probes.string() + ": " + std::strerror(errno));
}

// One write() per row: a killed run leaves whole rows only (a row that did not fit a full disk
// stops the run, and a resume cuts the file back to its checkpoint anyway).
void mpsRunOutput::AppendProbes(const std::string& text) {
  const ssize_t done = ::write(this->ProbesFile, text.data(), text.size());
  if (done != static_cast<ssize_t>(text.size())) {
    const std::string why = done < 0 ? std::strerror(errno) : "short write";
    if (done > 0) (void)::ftruncate(this->ProbesFile, static_cast<off_t>(this->ProbeBytes));
    throw std::runtime_error("cannot write " + this->Folder + "/probes.csv: " + why + " (disk full?)");
  }
  this->ProbeBytes += text.size();
}

void mpsRunOutput::WriteFrame(const mps::Particles& particles, double time) {
  std::ostringstream name;
  name << "particles_" << std::setw(6) << std::setfill('0') << this->Frames.size() << ".vtp";
  const fs::path target = fs::path(this->Folder) / name.str();
  const fs::path temporary = fs::path(this->Folder) / ("." + name.str() + ".tmp");
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  auto frame = mpsParticlePolyData(particles);
  for (const auto& field : mps::OutputSpec::all_fields()) {
    if (std::find(this->Fields.begin(), this->Fields.end(), field) == this->Fields.end()) {
      frame->GetPointData()->RemoveArray(field.c_str());  // not asked for: not written
    }
  }
  writer->SetInputData(frame);
  writer->SetFileName(temporary.c_str());
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw std::runtime_error("cannot write " + target.string() + " (disk full?)");
  rename_into_place(temporary, target);
  this->Frames.emplace_back(time, name.str());
  this->WriteIndex();
}

void mpsRunOutput::WriteIndex() const {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  xml << std::setprecision(17);
  for (const auto& [time, file] : this->Frames) {
    xml << "    <DataSet timestep=\"" << time << "\" part=\"0\" file=\"" << file << "\"/>\n";
  }
  xml << "  </Collection>\n</VTKFile>\n";
  this->WriteText("particles.pvd", xml.str());
}

void mpsRunOutput::WriteProbes(double time, const std::vector<double>& values) {
  std::ostringstream line;
  line << std::setprecision(17) << time;
  for (double v : values) line << "," << v;
  line << "\n";
  this->AppendProbes(line.str());
}

void mpsRunOutput::WriteText(const std::string& name, const std::string& content) const {
  const fs::path target = fs::path(this->Folder) / name;
  const fs::path temporary = fs::path(this->Folder) / ("." + name + ".tmp");
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + target.string() + " (disk full?)");
  }
  rename_into_place(temporary, target);
}
