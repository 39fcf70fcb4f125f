//! The C types both layers declare alike, as macros each layer expands with its own names:
//! a C enum kept as its `int` (so that any value from C is sound), and the rendering of Rust
//! FFI types as the C types they stand for, which the ABI tests compile against the official
//! headers. Each standard spells some types differently (FMI 2.0's `int` and `char`, FMI 3.0's
//! `int32_t` and `int8_t`), so each layer names its own.

/// Declares a C enum `$name` as a transparent `c_int` newtype with one constant per value.
#[macro_export]
macro_rules! c_enum {
    ($(#[$doc:meta])* $name:ident; $($value:ident = $number:literal),* $(,)?) => {
        $(#[$doc])*
        #[repr(transparent)]
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
        pub struct $name(pub std::ffi::c_int);
        $(
            #[doc = concat!("`", stringify!($value), "`.")]
            pub const $value: $name = $name($number);
        )*
    };
}

/// Declares trait `CType` (the C spelling of a Rust FFI type) with the spellings `named`,
/// pointers to any of them, and `Option` of `unsafe extern "C"` function pointers of the arities
/// listed.
#[macro_export]
macro_rules! c_type_rendering {
    (named { $($t:ty => $c:expr),* $(,)? } function_pointers { $(($($arg:ident),*))* }) => {
        /// Renders a Rust FFI type as the C type it stands for (structurally, e.g. a string is
        /// `char const*`), so that a C compiler can compare the Rust signatures with the headers.
        pub trait CType {
            /// The C spelling of the type.
            fn c_type() -> String;
        }

        $(
            impl CType for $t {
                fn c_type() -> String {
                    $c.to_string()
                }
            }
        )*

        impl<T: CType> CType for *const T {
            fn c_type() -> String {
                format!("{} const*", T::c_type())
            }
        }

        impl<T: CType> CType for *mut T {
            fn c_type() -> String {
                format!("{}*", T::c_type())
            }
        }

        $(
            impl<R: CType, $($arg: CType),*> CType for Option<unsafe extern "C" fn($($arg),*) -> R> {
                fn c_type() -> String {
                    let params: Vec<String> = vec![$($arg::c_type()),*];
                    let params = if params.is_empty() { "void".to_string() } else { params.join(", ") };
                    format!("{} (*)({params})", R::c_type())
                }
            }
        )*
    };
}
