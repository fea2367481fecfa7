#!/usr/bin/python3
"""Reads what the VTU trajectory writer wrote with VTK (python3-vtk9), for vtu_writer_test.cpp.

    traj_vtk_read.py FILE.vtu... each file, read by vtkXMLUnstructuredGridReader
    traj_vtk_read.py --pvd FILE.pvd
                                 the collection parsed as XML (xml.etree); each listed file
                                 is then read by vtkXMLUnstructuredGridReader

Output for .vtu files, one item per line (reals as Python's repr, which reads back exactly):

    vtk <version>
    frame                                          starts each file, in the order given; then
    points <n> <3n reals>
    cells <n> <cell type of each>
    point <name> <vtk type name, '_' for spaces> <components> <values>
    component <name> <index> <component name>      for every named component
    field <name> <vtk type name, '_' for spaces> <components> <values>
    strings <name> <values, each URL-quoted so that spaces survive>

For a .pvd:

    datasets <count>
    frame                                          for each DataSet, in file order:
    timestep <timestep attribute>
    file <file attribute>
    time_value <the TimeValue field of the file, read by VTK>
    npoints <its number of points>

A reader failure prints `error <message>` and exits with status 1.
"""
import os
import sys
import urllib.parse


def words(values):
    return ' '.join(repr(float(v)) if isinstance(v, float) else str(v) for v in values)


def type_name(array):
    """VTK's name of the value type with '_' for spaces ("long_long"), one word."""
    return array.GetDataTypeAsString().replace(' ', '_')


def read_vtu(path):
    import vtk
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise RuntimeError('vtkXMLUnstructuredGridReader error code {}'.format(
            reader.GetErrorCode()))
    grid = reader.GetOutput()
    if grid is None or grid.GetNumberOfPoints() is None:
        raise RuntimeError('no grid read from {}'.format(path))
    return grid


def array_values(array):
    n = array.GetNumberOfTuples() * array.GetNumberOfComponents()
    return [array.GetValue(k) for k in range(n)]


def print_vtu(path):
    import vtk
    grid = read_vtu(path)
    print('frame')
    points = grid.GetPoints()
    n = grid.GetNumberOfPoints()
    coords = []
    for i in range(n):
        coords.extend(points.GetPoint(i))
    print('points', n, words(coords))
    print('points_type', type_name(points.GetData()))
    print('cells', grid.GetNumberOfCells(),
          words(grid.GetCellType(i) for i in range(grid.GetNumberOfCells())))
    pd = grid.GetPointData()
    for k in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(k)
        print('point', a.GetName(), type_name(a), a.GetNumberOfComponents(),
              words(array_values(a)))
        for c in range(a.GetNumberOfComponents()):
            if a.GetComponentName(c):
                print('component', a.GetName(), c, a.GetComponentName(c))
    fd = grid.GetFieldData()
    for k in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(k)
        if isinstance(a, vtk.vtkStringArray):
            print('strings', a.GetName(), ' '.join(
                urllib.parse.quote(a.GetValue(i)) for i in range(a.GetNumberOfValues())))
        else:
            print('field', a.GetName(), type_name(a), a.GetNumberOfComponents(),
                  words(array_values(a)))


def print_pvd(path):
    import xml.etree.ElementTree as ET
    root = ET.parse(path).getroot()
    if root.tag != 'VTKFile' or root.get('type') != 'Collection':
        raise RuntimeError('not a VTK Collection: <{} type="{}">'.format(root.tag,
                                                                        root.get('type')))
    datasets = root.findall('./Collection/DataSet')
    print('datasets', len(datasets))
    folder = os.path.dirname(path)
    for d in datasets:
        print('frame')
        print('timestep', d.get('timestep'))
        print('file', d.get('file'))
        grid = read_vtu(os.path.join(folder, d.get('file')))
        time_value = grid.GetFieldData().GetArray('TimeValue')
        print('time_value', repr(float(time_value.GetValue(0))) if time_value else 'none')
        print('npoints', grid.GetNumberOfPoints())


def main():
    try:
        if len(sys.argv) == 3 and sys.argv[1] == '--pvd':
            print_pvd(sys.argv[2])
        elif len(sys.argv) >= 2 and sys.argv[1] != '--pvd':
            import vtk
            print('vtk', vtk.vtkVersion.GetVTKVersion())
            for path in sys.argv[1:]:
                print_vtu(path)
        else:
            print(__doc__, file=sys.stderr)
            return 2
    except ImportError:
        raise
    except Exception as e:  # the reader's refusal is the result to report
        print('error {}: {}'.format(type(e).__name__, e))
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
