// SPDX-License-Identifier: MIT
#include "inventor/coin.h"

#include <Inventor/SbName.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoOutput.h>
#include <Inventor/actions/SoWriteAction.h>
#include <Inventor/errors/SoReadError.h>

#include <cstdlib>
#include <regex>

#include "core/atomic_file.h"
#include "core/error.h"

namespace hx::inventor {

void ensureCoinInitialized() {
  if (!SoDB::isInitialized()) SoDB::init();
}

namespace {

// Coin reports read errors through a global callback; collect them for the read in progress.
void collectReadError(const SoError* error, void* messages) {
  auto* text = static_cast<std::string*>(messages);
  if (!text->empty()) *text += "; ";
  *text += error->getDebugString().getString();
}

NodeRef<SoSeparator> readFrom(SoInput& input, const std::filesystem::path& name) {
  std::string messages;
  SoErrorCB* previous = SoReadError::getHandlerCallback();
  void* previous_data = SoReadError::getHandlerData();
  SoReadError::setHandlerCallback(collectReadError, &messages);
  NodeRef<SoSeparator> root(input.isValidFile() ? SoDB::readAll(&input) : nullptr);
  SoReadError::setHandlerCallback(previous, previous_data);
  if (!root) {
    // Coin's message reads "Coin read error: <what>\n\tOccurred at line N in <buffer>";
    // keep <what> and turn the line into the file location.
    FileLocation location{name, {}, {}};
    std::smatch match;
    static const std::regex kOccurred(R"(\s*Occurred at line\s+(\d+)[^;]*)");
    if (std::regex_search(messages, match, kOccurred)) location.line = std::stoll(match[1]);
    std::string what = std::regex_replace(messages, kOccurred, "");
    what = std::regex_replace(what, std::regex("Coin read error: "), "");
    const std::string reason = what.empty()
                                   ? std::string("expected an Inventor file ('#Inventor V2.1 ascii' header)")
                                   : "not a valid Inventor file: " + what;
    throw FileError(location, reason);
  }
  return root;
}

}  // namespace

NodeRef<SoSeparator> readInventorFile(const std::filesystem::path& file) {
  ensureCoinInitialized();
  // Read the bytes ourselves: SoInput::openFile() prints to stderr and searches paths.
  const std::string text = readFile(file);
  SoInput input;
  input.setBuffer(text.data(), text.size());
  return readFrom(input, file);
}

NodeRef<SoSeparator> readInventorText(const std::string& text, const std::string& name) {
  ensureCoinInitialized();
  SoInput input;
  input.setBuffer(text.data(), text.size());
  return readFrom(input, name);
}

std::string toInventorText(SoNode* root) {
  ensureCoinInitialized();
  SoOutput output;
  // SoOutput grows the buffer with our realloc and leaves it to us to free.
  constexpr size_t kInitialSize = 4096;
  output.setBuffer(std::malloc(kInitialSize), kInitialSize,
                   [](void* p, size_t size) { return std::realloc(p, size); });
  SoWriteAction writer(&output);
  writer.apply(root);
  void* buffer = nullptr;
  size_t size = 0;
  output.getBuffer(buffer, size);
  std::string text(static_cast<const char*>(buffer), size);
  std::free(buffer);
  return text;
}

void writeInventorFile(SoNode* root, const std::filesystem::path& file) {
  writeFileAtomically(file, toInventorText(root));
}

std::string coinName(const std::string& name) {
  std::string kept = name.empty() ? "_" : name;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const bool good = i == 0 ? SbName::isBaseNameStartChar(kept[i]) : SbName::isBaseNameChar(kept[i]);
    if (!good) kept[i] = '_';
  }
  return kept;
}

}  // namespace hx::inventor
