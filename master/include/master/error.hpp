#pragma once
// The one exception type of the master. Every failure that a user can cause (a bad file, a
// refused FMU, an FMU call that failed, an impossible connection) becomes an Error whose message
// says what and where; the CLI prints it and exits non-zero.
#include <stdexcept>

namespace lwr::master {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lwr::master
