#!/usr/bin/python3
"""Reads an extended XYZ file with ASE and prints what ASE made of it, for extxyz_test.cpp.

    ase_read.py FILE [INDEX]       frame INDEX (default: the last) of FILE, read by
                                   ase.io.read(FILE, index=INDEX, format='extxyz')
    ase_read.py --chemical-symbols ase.data.chemical_symbols

Output, one item per line, as a keyword followed by space-separated values (reals as Python's
repr, which reads back to the same double):

    ase <version>
    natoms <n>
    cell <9 reals: Atoms.cell row by row, i.e. the vectors a, b, c>
    pbc <T|F> <T|F> <T|F>
    symbols <n chemical symbols>
    positions <3n reals>
    velocities <3n reals: Atoms.get_velocities()>
    array <name> <dtype kind> <columns> <values>    for every other Atoms.arrays entry
    info <key> <value>                              for every Atoms.info entry

If ASE refuses the file, prints `error <exception type>: <message>` and exits with status 1.
"""
import sys

from ase_words import words


def main():
    import ase
    import ase.io
    import numpy as np

    if sys.argv[1:] == ['--chemical-symbols']:
        from ase.data import chemical_symbols
        print('symbols', ' '.join(chemical_symbols))
        return 0
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    index = int(sys.argv[2]) if len(sys.argv) == 3 else -1
    try:
        atoms = ase.io.read(sys.argv[1], index=index, format='extxyz')
    except Exception as e:  # ASE's refusal is the result to report
        print('error {}: {}'.format(type(e).__name__, e))
        return 1
    print('ase', ase.__version__)
    print('natoms', len(atoms))
    print('cell', words(np.asarray(atoms.cell).reshape(9)))
    print('pbc', words(atoms.pbc))
    print('symbols', ' '.join(atoms.get_chemical_symbols()))
    print('positions', words(atoms.positions.reshape(-1)))
    print('velocities', words(atoms.get_velocities().reshape(-1)))
    for name, array in atoms.arrays.items():
        if name in ('numbers', 'positions'):
            continue
        columns = 1 if array.ndim == 1 else array.shape[1]
        print('array', name, array.dtype.kind, columns, words(array.reshape(-1)))
    for key, value in atoms.info.items():
        print('info', key, words(np.atleast_1d(value)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
