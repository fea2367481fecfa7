#!/usr/bin/python3
"""Reads a LAMMPS dump trajectory with MDAnalysis (python3-mdanalysis), for lammps_dump_test.cpp.

    traj_mdanalysis_read.py FILE    MDAnalysis.Universe(FILE, format='LAMMPSDUMP')

Output, one item per line (reals as Python's repr):

    mdanalysis <version>
    n_frames <count>
    n_atoms <count>
    ids <atom ids>                 from the topology, in MDAnalysis's order
    types <atom types>
    frame                          for each frame:
    step <ts.data['step']>
    dimensions <A B C alpha beta gamma>
    positions <3n reals>           MDAnalysis moves the box origin to 0: positions - lo
    velocities <3n reals>          when the frame has them
    forces <3n reals>              when the frame has them

A reader failure prints `error <type>: <message>` and exits with status 1.
"""
import sys
import warnings


def words(values):
    return ' '.join(repr(float(v)) for v in values)


def main():
    warnings.simplefilter('ignore')  # "Guessed all Masses to 1.0" and deprecations
    import MDAnalysis

    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        u = MDAnalysis.Universe(sys.argv[1], format='LAMMPSDUMP')
    except Exception as e:  # the reader's refusal is the result to report
        print('error {}: {}'.format(type(e).__name__, e))
        return 1
    print('mdanalysis', MDAnalysis.__version__)
    print('n_frames', u.trajectory.n_frames)
    print('n_atoms', len(u.atoms))
    print('ids', ' '.join(str(i) for i in u.atoms.ids))
    print('types', ' '.join(str(t) for t in u.atoms.types))
    for ts in u.trajectory:
        print('frame')
        print('step', ts.data['step'])
        print('dimensions', words(ts.dimensions))
        print('positions', words(ts.positions.reshape(-1)))
        if ts.has_velocities:
            print('velocities', words(ts.velocities.reshape(-1)))
        if ts.has_forces:
            print('forces', words(ts.forces.reshape(-1)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
