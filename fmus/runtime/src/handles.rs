//! The pointers this library has handed to importers — instances and FMU states — with the
//! type each points to. An importer that passes a freed, forged or foreign pointer (an FMU state
//! of another model, a component of another FMU) gets fmi2Error instead of memory corruption.
//!
//! One table per loaded library; keyed by address and checked against the Rust type, so even
//! several models linked into one process (tests) cannot mistake each other's handles.

use std::any::TypeId;
use std::collections::HashMap;
use std::sync::{OnceLock, RwLock};

fn table() -> &'static RwLock<HashMap<usize, TypeId>> {
    static TABLE: OnceLock<RwLock<HashMap<usize, TypeId>>> = OnceLock::new();
    TABLE.get_or_init(Default::default)
}

/// Hands `value` out as a raw pointer and remembers it.
pub fn register<T: 'static>(value: T) -> *mut T {
    let p = Box::into_raw(Box::new(value));
    table()
        .write()
        .unwrap_or_else(|e| e.into_inner())
        .insert(p as usize, TypeId::of::<T>());
    p
}

/// Whether `p` is a live pointer this library handed out for a `T`.
pub fn is_live<T: 'static>(p: *const T) -> bool {
    table()
        .read()
        .unwrap_or_else(|e| e.into_inner())
        .get(&(p as usize))
        == Some(&TypeId::of::<T>())
}

/// Takes back a pointer handed out by [`register`]; `None` (and nothing freed) for any other.
///
/// # Safety
/// None beyond the pointer having come from an importer: it is only dereferenced when live.
pub unsafe fn release<T: 'static>(p: *mut T) -> Option<Box<T>> {
    let mut t = table().write().unwrap_or_else(|e| e.into_inner());
    match t.get(&(p as usize)) {
        Some(id) if *id == TypeId::of::<T>() => {
            t.remove(&(p as usize));
            Some(Box::from_raw(p))
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn handles_are_typed_and_forgotten_on_release() {
        let a = register(1.5f64);
        let b = register(7u32);
        assert!(is_live(a));
        assert!(
            !is_live(a as *const u32),
            "a f64 handle is not a u32 handle"
        );
        assert!(!is_live(std::ptr::null::<f64>()));
        unsafe {
            assert!(
                release(a as *mut u32).is_none(),
                "wrong type: nothing freed"
            );
            assert_eq!(*release(a).unwrap(), 1.5);
            assert!(release(a).is_none(), "double free refused");
            assert_eq!(*release(b).unwrap(), 7);
        }
        assert!(!is_live(a));
    }
}
