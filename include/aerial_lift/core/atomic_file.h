#pragma once
// Outputs are never left half-written: everything is written under a temporary name next to its
// destination and renamed into place only once it is complete. An uncommitted temporary (an error
// was thrown on the way) is removed by the destructor. A process killed on the way (kill -9, power
// cut) cannot remove its own: the next write into the same folder removes the temporaries there
// whose writer, on this machine, no longer runs.

#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>

namespace aerial_lift {

// A binary output stream for one file.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path destination);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return stream_; }
  const std::filesystem::path& destination() const { return destination_; }
  // Flushes, checks that every write succeeded, closes and renames into place.
  void commit();

 private:
  std::filesystem::path destination_;
  std::filesystem::path temporary_;
  std::ofstream stream_;
  bool committed_ = false;
};

// A temporary path beside `destination` that keeps its extension (libraries such as OpenCV and
// GDAL choose the format from it): "dir/.name.tmp-<host>-<pid>-<n>.ext".
std::filesystem::path temporarySibling(const std::filesystem::path& destination);

// Who wrote a temporary of temporarySibling's form: the machine and its process id. Empty for a
// name of any other form.
struct TemporaryWriter {
  std::string host;
  long pid = 0;
};
std::optional<TemporaryWriter> temporaryWriter(const std::string& file_name);

// For libraries that write by file name: `write` receives the temporary path; when it returns
// normally the file is renamed to `destination`, when it throws the temporary is removed.
void writeFileAtomically(const std::filesystem::path& destination,
                         const std::function<void(const std::filesystem::path&)>& write);

// The same for a whole folder: `write` fills a temporary folder, which then replaces `destination`.
void writeDirectoryAtomically(const std::filesystem::path& destination,
                              const std::function<void(const std::filesystem::path&)>& write);

// Writes `bytes` to `destination` atomically.
void writeTextFileAtomically(const std::filesystem::path& destination, const std::string& bytes);

}  // namespace aerial_lift
