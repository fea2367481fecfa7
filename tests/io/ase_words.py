"""Values as one line of words, the way the C++ tests compare them: floats as repr (every bit),
logicals as T / F, everything else as str. Shared by ase_read.py and traj_ase_read.py."""


def words(values):
    out = []
    for v in values:
        if isinstance(v, float) or type(v).__name__.startswith('float'):
            out.append(repr(float(v)))
        elif type(v).__name__ in ('bool', 'bool_'):
            out.append('T' if v else 'F')
        else:
            out.append(str(v))
    return ' '.join(out)
