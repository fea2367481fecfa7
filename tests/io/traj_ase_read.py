#!/usr/bin/python3
"""Reads every frame of an extended XYZ trajectory with ASE, for extxyz_trajectory_test.cpp.

    traj_ase_read.py FILE      ase.io.read(FILE, index=':') (the format guessed from the name)

Output, one item per line, a keyword then space-separated values (reals as Python's repr, which
reads back to the same double):

    ase <version>
    frames <number of frames>
    frame                       starts a frame; then, for it:
    natoms <n>
    cell <9 reals: Atoms.cell row by row>
    pbc <T|F> <T|F> <T|F>
    symbols <n chemical symbols>
    positions <3n reals>
    forces <3n reals>           when ASE found forces (Atoms.get_forces())
    array <name> <dtype kind> <columns> <values>   every other Atoms.arrays entry
    info <key> <values>                            every Atoms.info entry

If ASE refuses the file, prints `error <type>: <message>` and exits with status 1.
"""
import sys

from ase_words import words


def main():
    import ase
    import ase.io
    import numpy as np

    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        frames = ase.io.read(sys.argv[1], index=':')
    except Exception as e:  # ASE's refusal is the result to report
        print('error {}: {}'.format(type(e).__name__, e))
        return 1
    print('ase', ase.__version__)
    print('frames', len(frames))
    for atoms in frames:
        print('frame')
        print('natoms', len(atoms))
        print('cell', words(np.asarray(atoms.cell).reshape(9)))
        print('pbc', words(atoms.pbc))
        print('symbols', ' '.join(atoms.get_chemical_symbols()))
        print('positions', words(atoms.positions.reshape(-1)))
        if atoms.calc is not None and 'forces' in atoms.calc.results:
            print('forces', words(atoms.get_forces().reshape(-1)))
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
