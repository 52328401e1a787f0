// SPDX-License-Identifier: MIT
/// @file Starting Coin, and reading and writing Inventor files with errors that name the file.
#pragma once

#include <Inventor/nodes/SoSeparator.h>

#include <filesystem>
#include <string>

#include "inventor/node_ref.h"

namespace hx::inventor {

/// Reads an Inventor (.iv) file with Coin's reader.
/// @throws hx::FileError naming the file, and the line where Coin reports one, when the
///         file cannot be opened or is not valid Inventor.
NodeRef<SoSeparator> readInventorFile(const std::filesystem::path& file);

/// Parses Inventor text held in memory; `name` stands for the file in error messages.
NodeRef<SoSeparator> readInventorText(const std::string& text, const std::string& name);

/// Writes `root` as Inventor 2.1 ASCII. The file is written to a temporary name and
/// renamed, so a failed write never damages an existing file.
/// @throws hx::FileError when the file cannot be written.
void writeInventorFile(SoNode* root, const std::filesystem::path& file);

/// The Inventor 2.1 ASCII text of `root`.
std::string toInventorText(SoNode* root);

/// `name` as a node name Coin keeps (a letter or '_' first, then letters, digits and '_'):
/// every other character becomes '_'. URDF link names may hold '-' or '.'.
std::string coinName(const std::string& name);

}  // namespace hx::inventor
