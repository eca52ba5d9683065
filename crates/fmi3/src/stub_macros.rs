//! Helper macros of `export_fmu3!`: the families of functions that answer
//! fmi3Error alike, and the compile-time type check.

/// The getters and setters of the FMI 3.0 types the FMUs have no variables of (used by
/// [`export_fmu3!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_absent_types {
    ($($get:ident $set:ident $t:ty;)*) => {
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $get(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                _v: *mut $t,
                _nv: usize,
            ) -> fmi3Status {
                unsafe {
                    $crate::export::no_such_type(c, stringify!($get), $crate::instance::mask::GET, vr, n)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $set(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                _v: *const $t,
                _nv: usize,
            ) -> fmi3Status {
                unsafe {
                    $crate::export::no_such_type(c, stringify!($set), $crate::instance::mask::SET, vr, n)
                }
            }
        )*
    };
}

/// `let _: fmi3XTYPE = fmi3X;` for each exported function (used by `export_fmu3!`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_check_types {
    ($($f:ident: $t:ident,)*) => {
        const _: () = {
            $(let _: $t = $f;)*
        };
    };
}

/// The Model Exchange functions that fill an array of Float64 (used by `export_fmu3!`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_me_arrays {
    ($($f:ident,)*) => {
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $f(c: fmi3Instance, _x: *mut fmi3Float64, _n: usize) -> fmi3Status {
                unsafe { $crate::export::unsupported(c, stringify!($f), $crate::export::NO_ME) }
            }
        )*
    };
}
