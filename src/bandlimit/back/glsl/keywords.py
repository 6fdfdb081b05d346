"""Identifiers the emitted GLSL must never use for its own variables.

A local named like a built-in function hides that function for the rest of its scope
(`float floor = ...; floor(x)` no longer compiles), and keywords or reserved words are
syntax errors; both dialects' lists are merged so one name is safe in either target.
"""

from __future__ import annotations

from bandlimit.ir.builtins import BUILTINS

# GLSL 3.30 core and GLSL ES 3.00 keywords, including the words reserved for future use.
KEYWORDS: frozenset[str] = frozenset("""
attribute const uniform varying layout centroid flat smooth noperspective patch sample
break continue do for while switch case default if else subroutine in out inout
float double int void bool true false invariant precise discard return
mat2 mat3 mat4 dmat2 dmat3 dmat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4
dmat2x2 dmat2x3 dmat2x4 dmat3x2 dmat3x3 dmat3x4 dmat4x2 dmat4x3 dmat4x4
vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 dvec2 dvec3 dvec4 uint uvec2 uvec3 uvec4
lowp mediump highp precision
sampler1D sampler2D sampler3D samplerCube sampler1DShadow sampler2DShadow samplerCubeShadow
sampler1DArray sampler2DArray sampler1DArrayShadow sampler2DArrayShadow
isampler1D isampler2D isampler3D isamplerCube isampler1DArray isampler2DArray
usampler1D usampler2D usampler3D usamplerCube usampler1DArray usampler2DArray
sampler2DRect sampler2DRectShadow isampler2DRect usampler2DRect
samplerBuffer isamplerBuffer usamplerBuffer sampler2DMS isampler2DMS usampler2DMS
sampler2DMSArray isampler2DMSArray usampler2DMSArray samplerCubeArray samplerCubeArrayShadow
isamplerCubeArray usamplerCubeArray
struct common partition active asm class union enum typedef template this packed resource
goto inline noinline volatile public static extern external interface long short half fixed
unsigned superp input output hvec2 hvec3 hvec4 fvec2 fvec3 fvec4 sampler3DRect filter
image1D image2D image3D imageCube iimage1D iimage2D iimage3D iimageCube
uimage1D uimage2D uimage3D uimageCube image1DArray image2DArray iimage1DArray iimage2DArray
uimage1DArray uimage2DArray image1DShadow image2DShadow image1DArrayShadow image2DArrayShadow
imageBuffer iimageBuffer uimageBuffer sizeof cast namespace using row_major
coherent restrict readonly writeonly buffer shared atomic_uint
""".split())

# Every built-in function of either dialect (the IR's table plus the ones it never calls).
BUILTIN_FUNCTIONS: frozenset[str] = frozenset(BUILTINS) | frozenset("""
radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log exp2
log2 sqrt inversesqrt abs sign floor trunc round roundEven ceil fract mod modf min max clamp mix
step smoothstep isnan isinf floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat fma
frexp ldexp packUnorm2x16 packSnorm2x16 packUnorm4x8 packSnorm4x8 unpackUnorm2x16
unpackSnorm2x16 unpackUnorm4x8 unpackSnorm4x8 packHalf2x16 unpackHalf2x16 packDouble2x32
unpackDouble2x32 length distance dot cross normalize ftransform faceforward reflect refract
matrixCompMult outerProduct transpose determinant inverse lessThan lessThanEqual greaterThan
greaterThanEqual equal notEqual any all not uaddCarry usubBorrow umulExtended imulExtended
bitfieldExtract bitfieldInsert bitfieldReverse bitCount findLSB findMSB textureSize
textureQueryLod texture textureProj textureLod textureOffset texelFetch texelFetchOffset
textureProjOffset textureLodOffset textureProjLod textureProjLodOffset textureGrad
textureGradOffset textureProjGrad textureProjGradOffset textureGather textureGatherOffset
textureGatherOffsets texture1D texture1DProj texture1DLod texture1DProjLod texture2D
texture2DProj texture2DLod texture2DProjLod texture3D texture3DProj texture3DLod
texture3DProjLod textureCube textureCubeLod shadow1D shadow2D shadow1DProj shadow2DProj
shadow1DLod shadow2DLod shadow1DProjLod shadow2DProjLod dFdx dFdy fwidth dFdxFine dFdyFine
fwidthFine dFdxCoarse dFdyCoarse fwidthCoarse interpolateAtCentroid interpolateAtSample
interpolateAtOffset noise1 noise2 noise3 noise4 EmitVertex EndPrimitive EmitStreamVertex
EndStreamPrimitive barrier memoryBarrier groupMemoryBarrier
""".split())

# Prefixes owned by someone else: the GL itself, the band-limited helpers, and our temporaries.
RESERVED_PREFIXES: tuple[str, ...] = ("gl_", "bl_", "_t")

# Names every program has in scope besides its own.
GLOBAL_NAMES: frozenset[str] = frozenset({"main"})


def is_reserved(name: str) -> bool:
    """True when `name` may not be a user-visible variable of an emitted shader."""
    return (
        name in KEYWORDS
        or name in BUILTIN_FUNCTIONS
        or name in GLOBAL_NAMES
        or "__" in name
        or any(name.startswith(p) for p in RESERVED_PREFIXES)
    )
