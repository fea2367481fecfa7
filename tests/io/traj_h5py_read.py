#!/usr/bin/python3
"""Reads an H5MD trajectory with h5py (python3-h5py) and, for 3D files, MDAnalysis's H5MD
reader (python3-mdanalysis), for h5md_trajectory_test.cpp.

    traj_h5py_read.py FILE             h5py: every group, attribute and dataset we write
    traj_h5py_read.py --mdanalysis FILE
        MDAnalysis.coordinates.H5MD.H5MDReader(FILE, convert_units=False): reduced units
        carry no unit attributes, and MDAnalysis has no H5MD topology, so the reader is used
        on its own (as Universe.load_new would)

Output, one item per line (reals as Python's repr, strings decoded):

    h5md_version 1 1 | author <name> | creator <name> <version>
    dimension <D> | boundary <D words> | box_lo <D reals> | species_names ... | group_names ...
    fixed <name> <values>                   time-independent particles/all/<name>
    series <name> <frames> <shape...>       each time-dependent element (box/edges as edges)
    chunks <name> <chunk shape> | compression <name> <filter or none> | shuffle <name> <0|1>
    frame                                    for each frame:
    <name>_step <s> | <name>_time <t> | <name> <values flattened>

MDAnalysis: `mdanalysis <version>`, `n_frames`, `n_atoms`, then per frame `frame`, `step`,
`time`, `dimensions`, `positions`, `velocities`, `forces` (3n reals each).
A reader failure prints `error <type>: <message>` and exits with status 1.
"""
import sys
import warnings


def words(values):
    return ' '.join(repr(float(v)) for v in values)


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def read_h5py(path):
    import h5py
    import numpy
    with h5py.File(path, 'r') as f:
        print('h5md_version', ' '.join(str(int(v)) for v in f['h5md'].attrs['version']))
        print('author', text(f['h5md/author'].attrs['name']))
        print('creator', text(f['h5md/creator'].attrs['name']),
              text(f['h5md/creator'].attrs['version']))
        box = f['particles/all/box']
        print('dimension', int(box.attrs['dimension']))
        print('boundary', ' '.join(text(b) for b in box.attrs['boundary']))
        params = f['parameters/macromd'].attrs
        print('box_lo', words(params['box_lo']))
        print('species_names', ' '.join(text(s) for s in params['species_names']))
        if 'group_names' in params:
            print('group_names', ' '.join(text(s).replace(' ', '_') for s in params['group_names']))
        all_ = f['particles/all']
        series = {'edges': box['edges']}
        for name in sorted(all_):
            item = all_[name]
            if name == 'box':
                continue
            if isinstance(item, h5py.Dataset):
                print('fixed', name, ' '.join(repr(v.item()) for v in item[()]))
            else:
                series[name] = item
        n_frames = None
        for name, group in series.items():
            value = group['value']
            print('series', name, ' '.join(str(n) for n in value.shape))
            print('maxshape', name, ' '.join(str(n) for n in value.maxshape))
            print('chunks', name, ' '.join(str(n) for n in value.chunks))
            print('compression', name, value.compression or 'none')
            print('shuffle', name, int(bool(value.shuffle)))
            n_frames = value.shape[0]
        for k in range(n_frames):
            print('frame')
            for name, group in series.items():
                print(name + '_step', int(group['step'][k]))
                print(name + '_time', repr(float(group['time'][k])))
                values = numpy.asarray(group['value'][k]).ravel()
                if values.dtype.kind == 'i':
                    print(name, ' '.join(str(int(v)) for v in values))
                else:
                    print(name, words(values))


def read_mdanalysis(path):
    import MDAnalysis
    from MDAnalysis.coordinates.H5MD import H5MDReader
    r = H5MDReader(path, convert_units=False)
    print('mdanalysis', MDAnalysis.__version__)
    print('n_frames', r.n_frames)
    print('n_atoms', r.n_atoms)
    for ts in r:
        print('frame')
        print('step', ts.data['step'])
        print('time', repr(float(ts.time)))
        print('dimensions', words(ts.dimensions))
        print('positions', words(ts.positions.ravel()))
        if ts.has_velocities:
            print('velocities', words(ts.velocities.ravel()))
        if ts.has_forces:
            print('forces', words(ts.forces.ravel()))


def main():
    warnings.simplefilter('ignore')
    args = sys.argv[1:]
    try:
        if args[:1] == ['--mdanalysis']:
            read_mdanalysis(args[1])
        else:
            read_h5py(args[0])
    except Exception as e:  # the reader's refusal is the result to report
        print('error {}: {}'.format(type(e).__name__, e))
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
