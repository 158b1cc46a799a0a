#pragma once
// One --axis argument to its axis name and values, in litbench's own form and
// in nvbench's (docs/conventions.md cites nvbench's docs/cli_help_axis.md):
//   lights=1,8,64          a list
//   lights=[1,8,64]        a list, nvbench's brackets
//   lights=[1:64:2]        start:stop:step, the stop included when the steps reach it
//   lights=[1:4]           step 1
//   lights[pow2]=[0:6]     2^0 .. 2^6; also lights[pow2]=[2,4] and lights[pow2]=3
#include <string>
#include <utility>
#include <vector>

namespace litbench {

struct AxisArgument {
    std::string name;
    std::vector<std::string> values;  // as the case ids spell them: "1", "64", "0.5"
};

// InputError naming the argument for anything else (a zero or backwards step,
// a fractional or out-of-range power of two, an empty list).
AxisArgument parse_axis_argument(const std::string& text);

}  // namespace litbench
