//! Pile-supported block: pile-head 6x6 impedances moved to the C.G. and summed over the layout.
