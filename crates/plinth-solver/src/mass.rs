//! Mass properties of machine units plus block: total mass, combined C.G., full inertia tensor.
