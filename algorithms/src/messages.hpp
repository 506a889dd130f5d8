#pragma once
// The message helpers live in core (<moshape/core/text.hpp>); these names keep the algorithms'
// detail:: spelling working.

#include <moshape/core/text.hpp>

namespace moshape::detail {

using moshape::format_value;
using moshape::invalid_field;

}  // namespace moshape::detail
