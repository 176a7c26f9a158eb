// The window's glTF export of the whole forest, on its own thread so frames keep coming. Edits are
// frozen while it reads the grown scene; quitting mid-export finishes writing the file first.
#pragma once

#include "grown/live_forest.h"

#include <atomic>
#include <optional>
#include <string>
#include <thread>

namespace sylva {

class ExportJob {
public:
    ~ExportJob(); // joins a running export: never leaves half a file

    // Starts exporting to `path` (.gltf text, anything else binary .glb) unless one is running.
    void start(LiveForest& live, const GrownScene& grown, const std::string& path);
    // Once the export finished: unfreezes edits and returns its message ("exported ...", "export
    // failed: ..."); nothing while none finished.
    std::optional<std::string> poll(LiveForest& live);
    // A progress window while it runs.
    void drawProgress() const;

    bool running() const { return thread_.joinable(); }
    // The last file written, empty if none.
    const std::string& exported() const { return exported_; }

private:
    std::thread thread_;
    std::string path_;
    std::atomic<size_t> done_{0}, total_{0};
    std::atomic<bool> finished_{false};
    std::string message_;
    bool ok_ = false;
    std::string exported_;
};

} // namespace sylva
