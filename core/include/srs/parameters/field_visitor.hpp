#pragma once
// Reflection over the parameter structs: each stage lists its fields once (key,
// reference, allowed range, documentation) and JSON reading, writing,
// validation, hashing and the --help listing all follow from that one list.
#include <initializer_list>
#include <string_view>

namespace srs {

class FieldVisitor {
  public:
    virtual ~FieldVisitor() = default;
    virtual void field(std::string_view key, double& value, double min, double max,
                       std::string_view doc) = 0;
    virtual void field(std::string_view key, int& value, int min, int max,
                       std::string_view doc) = 0;
    virtual void field(std::string_view key, bool& value, std::string_view doc) = 0;
    /// An enumeration stored as an index into `names`.
    virtual void choice(std::string_view key, int& index,
                        std::initializer_list<std::string_view> names, std::string_view doc) = 0;
};

/// Visits an enum class field as a choice among `names` (in enumerator order).
template <class Enum>
void visitChoice(FieldVisitor& visitor, std::string_view key, Enum& value,
                 std::initializer_list<std::string_view> names, std::string_view doc) {
    int index = static_cast<int>(value);
    visitor.choice(key, index, names, doc);
    value = static_cast<Enum>(index);
}

}  // namespace srs
