#!/usr/bin/env python3
"""Placeholder generator (being written): emits empty tables."""
import argparse, os
p = argparse.ArgumentParser(); p.add_argument('--core'); p.add_argument('--glsl'); p.add_argument('--out-dir')
a = p.parse_args(); os.makedirs(a.out_dir, exist_ok=True)
open(os.path.join(a.out_dir, 'grammar_tables.h'), 'w').write('#pragma once\n')
open(os.path.join(a.out_dir, 'grammar_tables.cpp'), 'w').write('#include "spirv_exec/grammar_tables.h"\n')
