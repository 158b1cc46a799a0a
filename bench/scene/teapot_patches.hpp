#pragma once
// Newell teapot control data, transcribed from teapotdata.h of the OpenGL 4
// Shading Language Cookbook (David Wolff, github.com/daw42/glslcookbook,
// ingredients/teapotdata.h), which carries the SGI / Kilgard data and notice
// below.  The notice must travel with the numbers.
//
// Only a quarter (or half) of the teapot is stored; make_teapot applies the
// reflections described at base_patches.

/* Copyright (c) Mark J. Kilgard, 1994. */

/**
(c) Copyright 1993, Silicon Graphics, Inc.

ALL RIGHTS RESERVED

Permission to use, copy, modify, and distribute this software
for any purpose and without fee is hereby granted, provided
that the above copyright notice appear in all copies and that
both the copyright notice and this permission notice appear in
supporting documentation, and that the name of Silicon
Graphics, Inc. not be used in advertising or publicity
pertaining to distribution of the software without specific,
written prior permission.

THE MATERIAL EMBODIED ON THIS SOFTWARE IS PROVIDED TO YOU
"AS-IS" AND WITHOUT WARRANTY OF ANY KIND, EXPRESS, IMPLIED OR
OTHERWISE, INCLUDING WITHOUT LIMITATION, ANY WARRANTY OF
MERCHANTABILITY OR FITNESS FOR A PARTICULAR PURPOSE.  IN NO
EVENT SHALL SILICON GRAPHICS, INC.  BE LIABLE TO YOU OR ANYONE
ELSE FOR ANY DIRECT, SPECIAL, INCIDENTAL, INDIRECT OR
CONSEQUENTIAL DAMAGES OF ANY KIND, OR ANY DAMAGES WHATSOEVER,
INCLUDING WITHOUT LIMITATION, LOSS OF PROFIT, LOSS OF USE,
SAVINGS OR REVENUE, OR THE CLAIMS OF THIRD PARTIES, WHETHER OR
NOT SILICON GRAPHICS, INC.  HAS BEEN ADVISED OF THE POSSIBILITY
OF SUCH LOSS, HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY,
ARISING OUT OF OR IN CONNECTION WITH THE POSSESSION, USE OR
PERFORMANCE OF THIS SOFTWARE.

US Government Users Restricted Rights

Use, duplication, or disclosure by the Government is subject to
restrictions set forth in FAR 52.227.19(c)(2) or subparagraph
(c)(1)(ii) of the Rights in Technical Data and Computer
Software clause at DFARS 252.227-7013 and/or in similar or
successor clauses in the FAR or the DOD or NASA FAR
Supplement.  Unpublished-- rights reserved under the copyright
laws of the United States.  Contractor/manufacturer is Silicon
Graphics, Inc., 2011 N.  Shoreline Blvd., Mountain View, CA
94039-7311.

OpenGL(TM) is a trademark of Silicon Graphics, Inc.
*/

#include <array>
#include <cstddef>
#include <cstdint>

namespace litbench::teapot_data {

struct ControlPoint {
    float x, y, z;
};

// One bicubic Bezier patch: 16 indices into control_points, four rows of four.
// Every base patch is also reflected across y = 0; those with mirror_x are
// reflected across x = 0 as well (and across both), because the stored rim,
// body, lid and bottom cover only the x >= 0, y <= 0 quadrant, while the
// handle and spout lie on the x axis and need only their y <= 0 half doubled.
struct BasePatch {
    std::array<std::uint8_t, 16> indices;
    bool mirror_x;
};

inline constexpr std::array<BasePatch, 10> base_patches = {{
    // rim
    {{102, 103, 104, 105, 4, 5, 6, 7,
      8, 9, 10, 11, 12, 13, 14, 15}, true},
    // body (upper)
    {{12, 13, 14, 15, 16, 17, 18, 19,
      20, 21, 22, 23, 24, 25, 26, 27}, true},
    // body (lower)
    {{24, 25, 26, 27, 29, 30, 31, 32,
      33, 34, 35, 36, 37, 38, 39, 40}, true},
    // lid (knob)
    {{96, 96, 96, 96, 97, 98, 99, 100,
      101, 101, 101, 101, 0, 1, 2, 3}, true},
    // lid
    {{0, 1, 2, 3, 106, 107, 108, 109,
      110, 111, 112, 113, 114, 115, 116, 117}, true},
    // bottom
    {{118, 118, 118, 118, 124, 122, 119, 121,
      123, 126, 125, 120, 40, 39, 38, 37}, true},
    // handle (upper, from the body)
    {{41, 42, 43, 44, 45, 46, 47, 48,
      49, 50, 51, 52, 53, 54, 55, 56}, false},
    // handle (lower, back to the body)
    {{53, 54, 55, 56, 57, 58, 59, 60,
      61, 62, 63, 64, 28, 65, 66, 67}, false},
    // spout (base, from the body)
    {{68, 69, 70, 71, 72, 73, 74, 75,
      76, 77, 78, 79, 80, 81, 82, 83}, false},
    // spout (tip)
    {{80, 81, 82, 83, 84, 85, 86, 87,
      88, 89, 90, 91, 92, 93, 94, 95}, false},
}};

inline constexpr std::array<ControlPoint, 127> control_points = {{
    {0.2f, 0.0f, 2.7f},  // 0
    {0.2f, -0.112f, 2.7f},  // 1
    {0.112f, -0.2f, 2.7f},  // 2
    {0.0f, -0.2f, 2.7f},  // 3
    {1.3375f, 0.0f, 2.53125f},  // 4
    {1.3375f, -0.749f, 2.53125f},  // 5
    {0.749f, -1.3375f, 2.53125f},  // 6
    {0.0f, -1.3375f, 2.53125f},  // 7
    {1.4375f, 0.0f, 2.53125f},  // 8
    {1.4375f, -0.805f, 2.53125f},  // 9
    {0.805f, -1.4375f, 2.53125f},  // 10
    {0.0f, -1.4375f, 2.53125f},  // 11
    {1.5f, 0.0f, 2.4f},  // 12
    {1.5f, -0.84f, 2.4f},  // 13
    {0.84f, -1.5f, 2.4f},  // 14
    {0.0f, -1.5f, 2.4f},  // 15
    {1.75f, 0.0f, 1.875f},  // 16
    {1.75f, -0.98f, 1.875f},  // 17
    {0.98f, -1.75f, 1.875f},  // 18
    {0.0f, -1.75f, 1.875f},  // 19
    {2.0f, 0.0f, 1.35f},  // 20
    {2.0f, -1.12f, 1.35f},  // 21
    {1.12f, -2.0f, 1.35f},  // 22
    {0.0f, -2.0f, 1.35f},  // 23
    {2.0f, 0.0f, 0.9f},  // 24
    {2.0f, -1.12f, 0.9f},  // 25
    {1.12f, -2.0f, 0.9f},  // 26
    {0.0f, -2.0f, 0.9f},  // 27
    {-2.0f, 0.0f, 0.9f},  // 28
    {2.0f, 0.0f, 0.45f},  // 29
    {2.0f, -1.12f, 0.45f},  // 30
    {1.12f, -2.0f, 0.45f},  // 31
    {0.0f, -2.0f, 0.45f},  // 32
    {1.5f, 0.0f, 0.225f},  // 33
    {1.5f, -0.84f, 0.225f},  // 34
    {0.84f, -1.5f, 0.225f},  // 35
    {0.0f, -1.5f, 0.225f},  // 36
    {1.5f, 0.0f, 0.15f},  // 37
    {1.5f, -0.84f, 0.15f},  // 38
    {0.84f, -1.5f, 0.15f},  // 39
    {0.0f, -1.5f, 0.15f},  // 40
    {-1.6f, 0.0f, 2.025f},  // 41
    {-1.6f, -0.3f, 2.025f},  // 42
    {-1.5f, -0.3f, 2.25f},  // 43
    {-1.5f, 0.0f, 2.25f},  // 44
    {-2.3f, 0.0f, 2.025f},  // 45
    {-2.3f, -0.3f, 2.025f},  // 46
    {-2.5f, -0.3f, 2.25f},  // 47
    {-2.5f, 0.0f, 2.25f},  // 48
    {-2.7f, 0.0f, 2.025f},  // 49
    {-2.7f, -0.3f, 2.025f},  // 50
    {-3.0f, -0.3f, 2.25f},  // 51
    {-3.0f, 0.0f, 2.25f},  // 52
    {-2.7f, 0.0f, 1.8f},  // 53
    {-2.7f, -0.3f, 1.8f},  // 54
    {-3.0f, -0.3f, 1.8f},  // 55
    {-3.0f, 0.0f, 1.8f},  // 56
    {-2.7f, 0.0f, 1.575f},  // 57
    {-2.7f, -0.3f, 1.575f},  // 58
    {-3.0f, -0.3f, 1.35f},  // 59
    {-3.0f, 0.0f, 1.35f},  // 60
    {-2.5f, 0.0f, 1.125f},  // 61
    {-2.5f, -0.3f, 1.125f},  // 62
    {-2.65f, -0.3f, 0.9375f},  // 63
    {-2.65f, 0.0f, 0.9375f},  // 64
    {-2.0f, -0.3f, 0.9f},  // 65
    {-1.9f, -0.3f, 0.6f},  // 66
    {-1.9f, 0.0f, 0.6f},  // 67
    {1.7f, 0.0f, 1.425f},  // 68
    {1.7f, -0.66f, 1.425f},  // 69
    {1.7f, -0.66f, 0.6f},  // 70
    {1.7f, 0.0f, 0.6f},  // 71
    {2.6f, 0.0f, 1.425f},  // 72
    {2.6f, -0.66f, 1.425f},  // 73
    {3.1f, -0.66f, 0.825f},  // 74
    {3.1f, 0.0f, 0.825f},  // 75
    {2.3f, 0.0f, 2.1f},  // 76
    {2.3f, -0.25f, 2.1f},  // 77
    {2.4f, -0.25f, 2.025f},  // 78
    {2.4f, 0.0f, 2.025f},  // 79
    {2.7f, 0.0f, 2.4f},  // 80
    {2.7f, -0.25f, 2.4f},  // 81
    {3.3f, -0.25f, 2.4f},  // 82
    {3.3f, 0.0f, 2.4f},  // 83
    {2.8f, 0.0f, 2.475f},  // 84
    {2.8f, -0.25f, 2.475f},  // 85
    {3.525f, -0.25f, 2.49375f},  // 86
    {3.525f, 0.0f, 2.49375f},  // 87
    {2.9f, 0.0f, 2.475f},  // 88
    {2.9f, -0.15f, 2.475f},  // 89
    {3.45f, -0.15f, 2.5125f},  // 90
    {3.45f, 0.0f, 2.5125f},  // 91
    {2.8f, 0.0f, 2.4f},  // 92
    {2.8f, -0.15f, 2.4f},  // 93
    {3.2f, -0.15f, 2.4f},  // 94
    {3.2f, 0.0f, 2.4f},  // 95
    {0.0f, 0.0f, 3.15f},  // 96
    {0.8f, 0.0f, 3.15f},  // 97
    {0.8f, -0.45f, 3.15f},  // 98
    {0.45f, -0.8f, 3.15f},  // 99
    {0.0f, -0.8f, 3.15f},  // 100
    {0.0f, 0.0f, 2.85f},  // 101
    {1.4f, 0.0f, 2.4f},  // 102
    {1.4f, -0.784f, 2.4f},  // 103
    {0.784f, -1.4f, 2.4f},  // 104
    {0.0f, -1.4f, 2.4f},  // 105
    {0.4f, 0.0f, 2.55f},  // 106
    {0.4f, -0.224f, 2.55f},  // 107
    {0.224f, -0.4f, 2.55f},  // 108
    {0.0f, -0.4f, 2.55f},  // 109
    {1.3f, 0.0f, 2.55f},  // 110
    {1.3f, -0.728f, 2.55f},  // 111
    {0.728f, -1.3f, 2.55f},  // 112
    {0.0f, -1.3f, 2.55f},  // 113
    {1.3f, 0.0f, 2.4f},  // 114
    {1.3f, -0.728f, 2.4f},  // 115
    {0.728f, -1.3f, 2.4f},  // 116
    {0.0f, -1.3f, 2.4f},  // 117
    {0.0f, 0.0f, 0.0f},  // 118
    {1.425f, -0.798f, 0.0f},  // 119
    {1.5f, 0.0f, 0.075f},  // 120
    {1.425f, 0.0f, 0.0f},  // 121
    {0.798f, -1.425f, 0.0f},  // 122
    {0.0f, -1.5f, 0.075f},  // 123
    {0.0f, -1.425f, 0.0f},  // 124
    {1.5f, -0.84f, 0.075f},  // 125
    {0.84f, -1.5f, 0.075f},  // 126
}};

// Copies each base patch expands into under the reflections above.
constexpr std::size_t copies_of(const BasePatch& patch) { return patch.mirror_x ? 4 : 2; }

constexpr std::size_t total_patch_count() {
    std::size_t total = 0;
    for (const BasePatch& patch : base_patches) total += copies_of(patch);
    return total;
}

static_assert(total_patch_count() == 32, "the Newell teapot has 32 patches");

}  // namespace litbench::teapot_data
