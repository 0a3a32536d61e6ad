#include "common/base/staged_outputs.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include "common/base/file_io.h"

namespace fastrt {

StagedOutputs::~StagedOutputs() {
    for (const Entry& e : entries_) std::remove(e.tmp.c_str());
}

void StagedOutputs::add(std::string tmp, std::string path) {
    entries_.push_back({std::move(tmp), std::move(path)});
}

void StagedOutputs::add_file(const std::string& path, const void* data, std::size_t size) {
    add(write_temporary_file(path, data, size), path);
}

void StagedOutputs::commit() {
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        if (std::rename(entries_[i].tmp.c_str(), entries_[i].path.c_str()) == 0) continue;
        const int err = errno;
        // The files renamed so far are this run's new ones: taking them back leaves the run's
        // outputs as an error promises, none under its name (the files they replaced are gone
        // either way, as with any rename onto an existing name).
        for (std::size_t j = 0; j < i; ++j) std::remove(entries_[j].path.c_str());
        const std::string path = entries_[i].path;
        entries_.erase(entries_.begin(), entries_.begin() + static_cast<std::ptrdiff_t>(i));
        throw FileError(path + ": cannot write (" + std::strerror(err) + ")");
    }
    entries_.clear();
}

}  // namespace fastrt
