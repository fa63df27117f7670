#include "srs/error.hpp"

namespace srs {

Error::Error(ErrorKind kind, const std::string& message)
    : std::runtime_error(message), kind_(kind) {}

void throwBadInput(const std::string& message) {
    throw Error(ErrorKind::BadInput, message);
}

}  // namespace srs
