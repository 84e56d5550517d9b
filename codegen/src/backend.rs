//! How a lowered program's scalars are spelled in Rust: the scalar type,
//! literals, the grouped `sin_cos` calls, square roots, reciprocals, `max`
//! and `min`. [`crate::emit`] prints every function through a [`Backend`];
//! [`F64`] — plain `f64` with kinodyn's branch-free `sin_cos` kernels (two
//! and four angles per call in SIMD lanes) — is the first one, [`F32`]
//! the second. Another scalar type or a lane type is another
//! implementation, not another emitter.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// What an output value is, for [`Backend::output`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputKind {
    /// A number.
    Literal,
    /// A bound name.
    Name,
    /// `-name`.
    Negated,
}

/// The spelling of one scalar type.
pub trait Backend {
    /// The scalar type (`f64`).
    fn scalar(&self) -> TokenStream;
    /// A literal of the scalar type that round-trips `x`.
    fn literal(&self, x: f64) -> TokenStream;
    /// `let` bindings of the sines and cosines of one to
    /// [`Backend::angles_per_call`] angles; `patterns` holds `sin, cos` per
    /// angle (`_` for an unused half).
    fn sin_cos(&self, patterns: &[TokenStream], angles: &[TokenStream]) -> TokenStream;
    /// The most angles one [`Backend::sin_cos`] takes: the lowered program's
    /// groups of four, or two consecutive groups merged (`f32`, whose eight
    /// lanes fill one AVX register).
    fn angles_per_call(&self) -> usize {
        4
    }
    /// `1 / x`.
    fn recip(&self, x: TokenStream) -> TokenStream;
    /// `√x`.
    fn sqrt(&self, x: TokenStream) -> TokenStream;
    /// `max(a, b)`.
    fn max(&self, a: TokenStream, b: TokenStream) -> TokenStream;
    /// `min(a, b)`.
    fn min(&self, a: TokenStream, b: TokenStream) -> TokenStream;
    /// `a · b + c` in one fused operation where the build enables FMA, and
    /// `a * b + c` (the same bits as the expression) where it does not: a
    /// call of `kinodyn::math::mul_add` or its counterpart for the type.
    fn mul_add(&self, a: TokenStream, b: TokenStream, c: TokenStream) -> TokenStream;
    /// What a function body that calls [`Backend::mul_add`] starts with (an
    /// import that keeps the calls short).
    fn mul_add_prelude(&self) -> TokenStream {
        TokenStream::new()
    }
    /// The function's type parameter (`T: ::kinodyn::Real`), if any.
    fn type_param(&self) -> Option<TokenStream> {
        None
    }
    /// What the function's name gets appended (`_batch`).
    fn suffix(&self) -> &'static str {
        ""
    }
    /// A sentence for the doc comment on how arguments and results are laid out.
    fn layout_doc(&self) -> String {
        String::new()
    }
    /// The array of scalars an array argument `name` (`&[_; N]`) binds.
    fn input_array(&self, name: TokenStream) -> TokenStream {
        quote! { *#name }
    }
    /// A scalar field of a struct argument (`target.position[0]`) as bound.
    fn input_scalar(&self, field: TokenStream) -> TokenStream {
        field
    }
    /// An output value as returned: a literal, a name, or a negated name.
    fn output(&self, value: TokenStream, kind: OutputKind) -> TokenStream {
        let _ = kind;
        value
    }
}

/// Plain `f64`, `kinodyn::math::{sin_cos, sin_cos_2, sin_cos_4}`.
#[derive(Clone, Copy, Debug, Default)]
pub struct F64;

impl Backend for F64 {
    fn scalar(&self) -> TokenStream {
        quote! { f64 }
    }

    fn literal(&self, x: f64) -> TokenStream {
        f64_literal(x)
    }

    fn sin_cos(&self, patterns: &[TokenStream], angles: &[TokenStream]) -> TokenStream {
        let math = quote! { ::kinodyn::math };
        match angles {
            [a, b, c, d] => quote! { let [#(#patterns),*] = #math::sin_cos_4(#a, #b, #c, #d); },
            [a, b, c] => quote! { let [#(#patterns),*, _, _] = #math::sin_cos_4(#a, #b, #c, 0.0); },
            [a, b] => quote! { let (#(#patterns),*) = #math::sin_cos_2(#a, #b); },
            [a] => quote! { let (#(#patterns),*) = #math::sin_cos(#a); },
            _ => unreachable!("one to four angles per call"),
        }
    }

    fn recip(&self, x: TokenStream) -> TokenStream {
        quote! { 1.0 / #x }
    }

    fn sqrt(&self, x: TokenStream) -> TokenStream {
        quote! { ::kinodyn::math::sqrt(#x) }
    }

    fn max(&self, a: TokenStream, b: TokenStream) -> TokenStream {
        quote! { f64::max(#a, #b) }
    }

    fn min(&self, a: TokenStream, b: TokenStream) -> TokenStream {
        quote! { f64::min(#a, #b) }
    }

    fn mul_add(&self, a: TokenStream, b: TokenStream, c: TokenStream) -> TokenStream {
        quote! { mul_add(#a, #b, #c) }
    }

    fn mul_add_prelude(&self) -> TokenStream {
        quote! { use ::kinodyn::math::mul_add; }
    }
}

/// Plain `f32`: constants rounded once to the nearest `f32`,
/// `kinodyn::math::sin_cos_f32_n` for two to eight angles (eight AVX lanes
/// where the build has AVX2, four SSE2 lanes on x86-64, one call per angle
/// elsewhere), bit-identical to `sin_cos_f32` per angle, which one angle
/// takes — single precision throughout, for controllers with an `f32` FPU.
#[derive(Clone, Copy, Debug, Default)]
pub struct F32;

impl Backend for F32 {
    fn scalar(&self) -> TokenStream {
        quote! { f32 }
    }

    fn literal(&self, x: f64) -> TokenStream {
        f32_literal(x as f32)
    }

    fn sin_cos(&self, patterns: &[TokenStream], angles: &[TokenStream]) -> TokenStream {
        if let [a] = angles {
            return quote! { let (#(#patterns),*) = ::kinodyn::math::sin_cos_f32(#a); };
        }
        let sines = patterns.iter().step_by(2);
        let cosines = patterns.iter().skip(1).step_by(2);
        quote! {
            let ([#(#sines),*], [#(#cosines),*]) = ::kinodyn::math::sin_cos_f32_n([#(#angles),*]);
        }
    }

    fn angles_per_call(&self) -> usize {
        8
    }

    fn recip(&self, x: TokenStream) -> TokenStream {
        quote! { 1.0 / #x }
    }

    fn sqrt(&self, x: TokenStream) -> TokenStream {
        quote! { ::kinodyn::math::sqrt_f32(#x) }
    }

    fn max(&self, a: TokenStream, b: TokenStream) -> TokenStream {
        quote! { f32::max(#a, #b) }
    }

    fn min(&self, a: TokenStream, b: TokenStream) -> TokenStream {
        quote! { f32::min(#a, #b) }
    }

    fn mul_add(&self, a: TokenStream, b: TokenStream, c: TokenStream) -> TokenStream {
        quote! { mul_add(#a, #b, #c) }
    }

    fn mul_add_prelude(&self) -> TokenStream {
        quote! { use ::kinodyn::math::mul_add_f32 as mul_add; }
    }
}

/// Generic over `T: kinodyn::Real` (`scalar = generic`): every function
/// `fn f<T: ::kinodyn::Real>(q: &[T; N]) -> …`, constants as
/// `T::from_f64(c)`, and `sin_cos`, `√`, `max`, `min`, `1/x` through the
/// trait. Instantiated with `f64` it performs the `f64` backend's operations
/// in the same order (the grouped `sin_cos_2`/`sin_cos_4` kernels are
/// bit-identical to `sin_cos` per angle).
#[derive(Clone, Copy, Debug, Default)]
pub struct Generic;

impl Backend for Generic {
    fn scalar(&self) -> TokenStream {
        quote! { T }
    }

    fn literal(&self, x: f64) -> TokenStream {
        let x = f64_literal(x);
        quote! { <T as ::kinodyn::Real>::from_f64(#x) }
    }

    fn sin_cos(&self, patterns: &[TokenStream], angles: &[TokenStream]) -> TokenStream {
        per_angle(
            patterns,
            angles,
            |a| quote! { ::kinodyn::Real::sin_cos(#a) },
        )
    }

    fn recip(&self, x: TokenStream) -> TokenStream {
        quote! { ::kinodyn::Real::recip(#x) }
    }

    fn sqrt(&self, x: TokenStream) -> TokenStream {
        quote! { ::kinodyn::Real::sqrt(#x) }
    }

    fn max(&self, a: TokenStream, b: TokenStream) -> TokenStream {
        quote! { ::kinodyn::Real::max(#a, #b) }
    }

    fn min(&self, a: TokenStream, b: TokenStream) -> TokenStream {
        quote! { ::kinodyn::Real::min(#a, #b) }
    }

    fn mul_add(&self, a: TokenStream, b: TokenStream, c: TokenStream) -> TokenStream {
        quote! { T::mul_add(#a, #b, #c) }
    }

    fn type_param(&self) -> Option<TokenStream> {
        Some(quote! { T: ::kinodyn::Real })
    }

    fn layout_doc(&self) -> String {
        " Generic over the number type `T: kinodyn::Real` (`f64`, `f32`, the `kinodyn::batch::Lanes` types, or your own).".into()
    }
}

/// `L` configurations at once: every scalar a `kinodyn::batch::Lanes<T, L>`
/// of the inner backend's type `T` (`f64` or `f32`), arguments and results
/// with a trailing lane index (`q: &[[T; L]; N]`). The arithmetic is the
/// inner backend's, operation for operation; literals stay numbers (the
/// operators take a number on either side).
#[derive(Clone, Copy)]
pub struct Batch<'a> {
    /// The scalar backend of each lane.
    pub inner: &'a dyn Backend,
    /// The number of lanes.
    pub lanes: usize,
}

impl Batch<'_> {
    /// `::kinodyn::batch::Lanes<T, L>`.
    fn lanes_type(&self) -> TokenStream {
        let t = self.inner.scalar();
        let l = Literal::usize_unsuffixed(self.lanes);
        quote! { ::kinodyn::batch::Lanes::<#t, #l> }
    }
}

impl Backend for Batch<'_> {
    fn scalar(&self) -> TokenStream {
        let t = self.inner.scalar();
        let l = Literal::usize_unsuffixed(self.lanes);
        quote! { [#t; #l] }
    }

    fn literal(&self, x: f64) -> TokenStream {
        self.inner.literal(x)
    }

    fn sin_cos(&self, patterns: &[TokenStream], angles: &[TokenStream]) -> TokenStream {
        per_angle(patterns, angles, |a| quote! { #a.sin_cos() })
    }

    fn recip(&self, x: TokenStream) -> TokenStream {
        quote! { 1.0 / #x }
    }

    fn sqrt(&self, x: TokenStream) -> TokenStream {
        quote! { #x.sqrt() }
    }

    fn max(&self, a: TokenStream, b: TokenStream) -> TokenStream {
        let t = self.lanes_type();
        quote! { #t::max(#a, #b) }
    }

    fn min(&self, a: TokenStream, b: TokenStream) -> TokenStream {
        let t = self.lanes_type();
        quote! { #t::min(#a, #b) }
    }

    fn mul_add(&self, a: TokenStream, b: TokenStream, c: TokenStream) -> TokenStream {
        quote! { Lanes::mul_add(#a, #b, #c) }
    }

    fn mul_add_prelude(&self) -> TokenStream {
        let t = self.inner.scalar();
        let l = Literal::usize_unsuffixed(self.lanes);
        quote! { type Lanes = ::kinodyn::batch::Lanes<#t, #l>; }
    }

    fn suffix(&self) -> &'static str {
        "_batch"
    }

    fn layout_doc(&self) -> String {
        format!(
            " {} configurations at once, one per lane: every argument and result has a trailing lane index (`q[joint][lane]`, `m[row][col][lane]`); lane `k` is bit-identical to the scalar function on configuration `k`.",
            self.lanes
        )
    }

    fn input_array(&self, name: TokenStream) -> TokenStream {
        quote! { #name.map(::kinodyn::batch::Lanes) }
    }

    fn input_scalar(&self, field: TokenStream) -> TokenStream {
        quote! { ::kinodyn::batch::Lanes(#field) }
    }

    fn output(&self, value: TokenStream, kind: OutputKind) -> TokenStream {
        match kind {
            OutputKind::Literal => {
                let l = Literal::usize_unsuffixed(self.lanes);
                quote! { [#value; #l] }
            }
            OutputKind::Name => quote! { #value.0 },
            OutputKind::Negated => quote! { (#value).0 },
        }
    }
}

/// `let (sin, cos) = call(angle);` for each angle of a group, `patterns`
/// holding `sin, cos` per angle (backends without a grouped kernel).
fn per_angle(
    patterns: &[TokenStream],
    angles: &[TokenStream],
    call: impl Fn(&TokenStream) -> TokenStream,
) -> TokenStream {
    let calls = patterns.chunks(2).zip(angles).map(|(p, a)| {
        let (s, c, value) = (&p[0], &p[1], call(a));
        quote! { let (#s, #c) = #value; }
    });
    quote! { #(#calls)* }
}

/// An `f32` literal that round-trips; infinities and NaN as `f32::INFINITY`, … .
pub fn f32_literal(x: f32) -> TokenStream {
    let magnitude = format!("{:?}", x.abs());
    float_literal(quote! { f32 }, &magnitude, x < 0.0, x.is_nan(), || {
        Literal::f32_unsuffixed(x.abs())
    })
}

/// An `f64` literal that round-trips (`{:?}` prints the shortest exact
/// form); infinities and NaN as `f64::INFINITY`, … .
pub fn f64_literal(x: f64) -> TokenStream {
    let magnitude = format!("{:?}", x.abs());
    float_literal(quote! { f64 }, &magnitude, x < 0.0, x.is_nan(), || {
        Literal::f64_unsuffixed(x.abs())
    })
}

/// A float literal of type `ty` from the shortest form of its magnitude
/// (`inf` and `NaN` as the type's constants; `fallback` should the text not
/// lex) and whether it is below zero.
fn float_literal(
    ty: TokenStream,
    magnitude: &str,
    negative: bool,
    nan: bool,
    fallback: impl FnOnce() -> Literal,
) -> TokenStream {
    let value = match magnitude {
        _ if nan => return quote! { #ty::NAN },
        "inf" if negative => return quote! { #ty::NEG_INFINITY },
        "inf" => return quote! { #ty::INFINITY },
        text => text.parse::<Literal>().unwrap_or_else(|_| fallback()),
    };
    if negative {
        quote! { -#value }
    } else {
        quote! { #value }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_round_trip() {
        for x in [0.1, -2.5e-300, 1e22, f64::MIN_POSITIVE, 0.3, -1.0 / 3.0] {
            let text = f64_literal(x).to_string().replace(' ', "");
            assert_eq!(
                text.parse::<f64>().unwrap().to_bits(),
                x.to_bits(),
                "{text}"
            );
        }
        assert_eq!(
            f64_literal(f64::NEG_INFINITY).to_string(),
            "f64 :: NEG_INFINITY"
        );
    }

    #[test]
    fn f32_literals_are_rounded_once_and_round_trip() {
        for x in [0.1, -2.5e-30, 1e22, 0.3, -1.0 / 3.0, 1e-7] {
            let text = F32.literal(x).to_string().replace(' ', "");
            assert_eq!(
                text.parse::<f32>().unwrap().to_bits(),
                (x as f32).to_bits(),
                "{text}"
            );
        }
        assert_eq!(F32.literal(1e300).to_string(), "f32 :: INFINITY");
    }

    /// Two to eight angles (up to two of the program's groups, merged by
    /// the emitter) take one `sin_cos_f32_n` of exactly those angles; one
    /// angle takes `sin_cos_f32`.
    #[test]
    fn f32_sin_cos_groups_take_one_call_of_their_angles() {
        let names = |n: usize, f: fn(usize) -> String| -> Vec<TokenStream> {
            (0..n).map(|k| f(k).parse().unwrap()).collect()
        };
        let mut p = names(12, |k| format!("{}{}", ["s", "c"][k % 2], k / 2));
        p[3] = quote! { _ };
        let a = names(6, |k| format!("q{k}"));
        let text = F32.sin_cos(&p, &a).to_string().replace(' ', "");
        assert_eq!(
            text,
            "let([s0,s1,s2,s3,s4,s5],[c0,_,c2,c3,c4,c5])=::kinodyn::math::sin_cos_f32_n([q0,q1,q2,q3,q4,q5]);"
        );
        let one = F32.sin_cos(&p[..2], &a[..1]).to_string();
        assert!(one.contains(":: sin_cos_f32 (q0)"), "{one}");
        assert_eq!(F32.angles_per_call(), 8);
        assert_eq!(F64.angles_per_call(), 4);
    }

    #[test]
    fn sin_cos_groups_take_the_widest_call() {
        let p = |k: usize| -> Vec<TokenStream> {
            (0..2 * k)
                .map(|i| quote::format_ident!("v{i}"))
                .map(|v| quote! { #v })
                .collect()
        };
        let a = |k: usize| -> Vec<TokenStream> {
            (0..k)
                .map(|i| quote::format_ident!("q{i}"))
                .map(|v| quote! { #v })
                .collect()
        };
        assert!(F64.sin_cos(&p(4), &a(4)).to_string().contains("sin_cos_4"));
        assert!(F64.sin_cos(&p(3), &a(3)).to_string().contains("sin_cos_4"));
        assert!(F64.sin_cos(&p(2), &a(2)).to_string().contains("sin_cos_2"));
        assert!(
            F64.sin_cos(&p(1), &a(1))
                .to_string()
                .contains(":: sin_cos (")
        );
    }
}
