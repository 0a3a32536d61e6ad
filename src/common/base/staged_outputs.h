// The outputs of one run, written under their temporary names and renamed onto their own only
// when every one is complete: a run that fails writing its last output (a full disk) leaves
// none of them behind, rather than some new files beside an error (docs/robustness.md,
// "Class 9").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace fastrt {

class StagedOutputs {
  public:
    StagedOutputs() = default;
    // Removes every temporary file not yet renamed (an error or an exception on the way).
    ~StagedOutputs();
    StagedOutputs(const StagedOutputs&) = delete;
    StagedOutputs& operator=(const StagedOutputs&) = delete;

    // `tmp` is complete and durable (common/base/file_io.h, flush_and_close); commit() renames
    // it onto `path`. From here on this object owns the temporary file.
    void add(std::string tmp, std::string path);

    // Writes bytes to the temporary name of `path` (write_temporary_file) and adds them.
    void add_file(const std::string& path, const void* data, std::size_t size);
    void add_file(const std::string& path, const std::string& text) {
        add_file(path, text.data(), text.size());
    }

    // Renames each temporary file onto its path, in the order added. When a rename fails, the
    // files it already renamed are removed and the remaining temporaries too, so that no
    // output of the run is left under its name; then FileError names the file and the reason.
    void commit();

    std::size_t size() const { return entries_.size(); }

  private:
    struct Entry {
        std::string tmp;
        std::string path;
    };
    std::vector<Entry> entries_;
};

}  // namespace fastrt
