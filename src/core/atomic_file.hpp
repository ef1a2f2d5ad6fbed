#pragma once
// Writing without leaving half-written files behind ("nothing is lost when a run dies").
//
// `write_file_atomically` writes to `<path>.tmp` and renames it over `path` (rename(2) is atomic
// on one file system). `write_folder_atomically` lets a callback fill `<dir>.partial`, then
// moves the existing files of `dir` that the callback did not write into it and swaps it in.

#include <filesystem>
#include <functional>
#include <string>

#include "core/result.hpp"

namespace ropewrap {

//! Replaces `path` with `contents` atomically; creates parent folders. Error: kIoError.
Status write_file_atomically(const std::filesystem::path& path, const std::string& contents);

//! Fills a fresh `<dir>.partial` through `fill`, then makes it `dir`. On any error `dir` is left
//! as it was and the partial folder is removed. Errors: kIoError, or what `fill` returns.
Status write_folder_atomically(const std::filesystem::path& dir,
                               const std::function<Status(const std::filesystem::path&)>& fill);

}  // namespace ropewrap
