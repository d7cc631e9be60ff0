//! Heap footprint of the model state, for `surfdem bench`'s `bytes_per_grain`.
//!
//! [`HeapBytes::heap_bytes`] counts `capacity() × size_of::<T>()` of every `Vec` a
//! state holds (allocated, not just used), through the nested structs down to the
//! plain-data elements. The structs themselves (the stack part, a few hundred bytes)
//! and the allocator's own overhead are not counted.

/// Bytes held on the heap by the `Vec`s of a value.
pub trait HeapBytes {
    fn heap_bytes(&self) -> usize;
}

/// A vector of plain data (no heap of its own): its allocated capacity.
impl<T: Copy> HeapBytes for Vec<T> {
    fn heap_bytes(&self) -> usize {
        self.capacity() * std::mem::size_of::<T>()
    }
}

impl<T: HeapBytes, const N: usize> HeapBytes for [T; N] {
    fn heap_bytes(&self) -> usize {
        self.iter().map(HeapBytes::heap_bytes).sum()
    }
}

impl<T: HeapBytes> HeapBytes for Option<T> {
    fn heap_bytes(&self) -> usize {
        self.as_ref().map_or(0, HeapBytes::heap_bytes)
    }
}

/// Implements [`HeapBytes`] for a struct as the sum over the listed fields (each a
/// `HeapBytes` value: a Vec of plain data, an array or Option of them, or a struct).
macro_rules! heap_bytes_of_fields {
    ($ty:ty: $($($field:ident).+),+ $(,)?) => {
        impl $crate::memory::HeapBytes for $ty {
            fn heap_bytes(&self) -> usize {
                0 $(+ $crate::memory::HeapBytes::heap_bytes(&self.$($field).+))+
            }
        }
    };
}
pub(crate) use heap_bytes_of_fields;
