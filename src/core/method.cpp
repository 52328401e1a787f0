// SPDX-License-Identifier: MIT
#include "core/method.h"

#include "core/error.h"

namespace hx {

const char* methodName(Method method) { return method == Method::kPaper ? "paper" : "best"; }

Method methodFromName(const std::string& name) {
  if (name == "paper") return Method::kPaper;
  if (name == "best") return Method::kBest;
  throwInvalidArgument("hx::methodFromName()", expectedGot("'paper' or 'best'", "'" + name + "'"));
}

}  // namespace hx
