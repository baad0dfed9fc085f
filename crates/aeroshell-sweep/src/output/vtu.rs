//! `modes_<index>.vtu` (vtkio): the mesh on the real 3-D surface as quads, with the
//! natural, flutter and buckling mode fields as point data and the prestress resultants
//! as cell data (XML UnstructuredGrid).

use crate::detail::PointDetail;
use std::io;
use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataSet, UnstructuredGridPiece, Version,
    VertexNumbers, Vtk,
};

/// The VTU file of one point's shapes.
pub fn to_vtu(d: &PointDetail) -> io::Result<Vec<u8>> {
    let s = &d.shapes;
    let points: Vec<f64> = s.points.iter().flatten().copied().collect();
    let connectivity: Vec<u64> = s.quads.iter().flatten().map(|&n| n as u64).collect();
    let offsets: Vec<u64> = (1..=s.quads.len() as u64).map(|k| 4 * k).collect();
    let point = s
        .arrays
        .iter()
        .map(|a| Attribute::scalars(a.name.clone(), a.components).with_data(a.data.clone()))
        .collect();
    let cell = s
        .cells
        .iter()
        .map(|a| Attribute::scalars(a.name.clone(), a.components).with_data(a.data.clone()))
        .collect();
    let vtk = Vtk {
        version: Version::new((1, 0)),
        title: format!("aeroshell point {} mode shapes", d.index),
        byte_order: ByteOrder::LittleEndian,
        file_path: None,
        data: DataSet::inline(UnstructuredGridPiece {
            points: points.into(),
            cells: Cells {
                cell_verts: VertexNumbers::XML {
                    connectivity,
                    offsets,
                },
                types: vec![CellType::Quad; s.quads.len()],
            },
            data: Attributes { point, cell },
        }),
    };
    let mut bytes = Vec::new();
    vtk.write_xml(&mut bytes)
        .map_err(|e| io::Error::other(format!("cannot write modes_{}.vtu: {e}", d.index)))?;
    Ok(bytes)
}
