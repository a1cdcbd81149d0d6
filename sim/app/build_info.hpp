#pragma once
// The build's provenance, captured by CMake on every build (cmake/build_info.cmake writes
// <build>/generated/build_info.cpp; its text, and so the binary, changes only when one of
// these does).

namespace hyperdog::sim {

/// `git rev-parse HEAD` of the source tree at build time: 40 hex digits, or "unknown" when the
/// source is not a git checkout (or git is not installed).
const char* git_commit();

/// The tree at build time: "dirty" when `git status --porcelain` listed changes (tracked or
/// untracked files), "clean" when it listed none, "unknown" without a git checkout.
const char* git_tree();

/// The firmware build's source hash: SHA-256 (64 hex digits) of the manifest of the firmware's
/// and the controller's source files, one "<sha256>  <path>" line each, sorted by path (the
/// file list: firmware/cmake/source_files.cmake). The manifest is
/// <build>/generated/firmware_sources.sha256 (the same text as the cross-built images'
/// hyperdog_firmware.sources); `sha256sum` of it gives this digest.
const char* firmware_source_sha256();

}  // namespace hyperdog::sim
