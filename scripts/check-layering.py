#!/usr/bin/env python3
"""The layering check (docs/architecture.md, "Layers"): every quoted #include of a library's
sources must point at its own folder or at a layer below it, and simt/ may name no SPIR-V,
PTX or Vulkan header. Run by ctest (test `layering`) and so by .ci/run; prints each offending
include as file:line and exits 1.

    scripts/check-layering.py [REPO_ROOT]
"""
import pathlib
import re
import sys

# Each folder and the folders it may include from, besides itself. Lower layers first.
LAYERS = {
    "simt": [],
    "spirv_exec": ["simt"],
    "ptx_exec": ["simt"],
    # The translator reads SPIR-V with code of its own and writes PTX text: it may include
    # neither executor, so that the two paths check each other (docs/ptx.md).
    "spirv_to_ptx": [],
    "graphics": ["simt", "spirv_exec", "ptx_exec"],
    "trace": ["simt", "spirv_exec", "ptx_exec"],
    "vulkan": ["simt", "spirv_exec", "ptx_exec", "spirv_to_ptx", "graphics", "trace"],
    "tools": ["simt", "spirv_exec", "ptx_exec", "spirv_to_ptx", "graphics", "trace", "vulkan"],
}
# System headers a layer may not use either: the machine knows no shading language or API.
FORBIDDEN_SYSTEM = {
    "simt": [r"^spirv[-/]", r"^spirv\.h", r"^vulkan/", r"^SPIRV", r"^glslang/", r"^spirv_cross/"],
    "spirv_exec": [r"^vulkan/"],
    "ptx_exec": [r"^vulkan/"],
    "spirv_to_ptx": [r"^vulkan/"],
    "trace": [r"^vulkan/"],
    # graphics/ knows no Vulkan: formats are graphics::FormatId (vulkan/format_map.h maps them).
    "graphics": [r"^vulkan/", r"^vulkan_"],
}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
SOURCES = (".h", ".hpp", ".cpp", ".cc", ".inc")


# Top-level folders that are not layers: apps, tests and data above every layer, or no code.
NOT_LAYERS = {"tests", "bench", "fuzz", "samples", "shaders", "cmake", "scripts", "docs", "build"}


def unlisted_folders(root: pathlib.Path) -> list[str]:
    """A new library folder must say where it sits: one with sources, neither a layer nor
    named in NOT_LAYERS (nor hidden, nor a build tree), is reported."""
    problems = []
    for folder in sorted(p for p in root.iterdir() if p.is_dir()):
        name = folder.name
        if name in LAYERS or name in NOT_LAYERS or name.startswith((".", "build")):
            continue
        if (folder / "CMakeLists.txt").exists() and any(q.suffix in SOURCES for q in folder.rglob("*")):
            problems.append(f"{name}/: a library folder missing from LAYERS in scripts/check-layering.py")
    return problems


def check(root: pathlib.Path) -> list[str]:
    problems = unlisted_folders(root)
    for layer, allowed in LAYERS.items():
        folder = root / layer
        if not folder.is_dir():
            continue
        for path in sorted(folder.rglob("*")):
            if path.suffix not in SOURCES or not path.is_file():
                continue
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                kind, target = match.groups()
                where = f"{path.relative_to(root)}:{number}"
                if kind == '"':
                    top = target.split("/", 1)[0] if "/" in target else None
                    if top in LAYERS and top != layer and top not in allowed:
                        problems.append(f"{where}: {layer}/ includes \"{target}\" from a layer above it")
                for pattern in FORBIDDEN_SYSTEM.get(layer, []):
                    if re.search(pattern, target):
                        problems.append(f"{where}: {layer}/ includes {target}, which it must not know")
    return problems


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f"layering: {len(problems)} problem(s): includes up the layer list or unlisted library folders (docs/architecture.md)")
        return 1
    print("layering: every include points down the layer list")
    return 0


if __name__ == "__main__":
    sys.exit(main())
