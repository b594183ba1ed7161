//! Rigid block on soil: assembly of M, C, K and loads at the combined C.G., response at points.
