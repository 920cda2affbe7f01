//! `#[derive(Variables)]`: an FMU's parameters declared once, as a plain
//! struct (re-exported as `fmi_export::Variables`; the traits it implements
//! are in `fmi_export::params`).
//!
//! ```ignore
//! #[derive(Clone, Debug, PartialEq, Variables)]
//! pub struct Spool {
//!     /// l_T0 of eq. 31: mean tether length set-point
//!     #[var(name = "spool.mean_length", unit = "m", default = 125.0, check = positive)]
//!     pub mean_length: f64,
//!     #[var(nested, prefix = "moment.roll", default = Pid::roll(), label = "the roll error")]
//!     pub roll: Pid,
//!     #[var(nested, prefix = "vehicle", names = SurfaceId::NAMES)]
//!     pub surfaces: [Surface; 4],
//! }
//! ```
//!
//! A field is a scalar (`f64`, `i32`, `usize`, `bool`, `String`, an
//! `fmi_export::params::IntEnum`), a nested struct that derives `Variables`
//! (`nested`, its names under `prefix`), or an array of them named by a list
//! (`names`: element `i` is under `prefix.names[i]`, and `{label}` in its
//! descriptions reads `names[i]`). The field's doc comment is the
//! description unless `description = ".."` is given. Scalar keys: `name`
//! (under the enclosing prefix), `unit`, `default`, `min`, `max`, `tunable`,
//! `check` (a `fn(T) -> Result<(), String>`; its error `why` becomes
//! `"<full name> = <value>: <why>"`). Struct key: `#[vars(validate = path)]`, a
//! `fn(&Self, &Scope) -> Result<(), String>` for what a range cannot say,
//! and `#[vars(custom_default)]` when the struct writes its own `Default`.
//!
//! Generated: `Default` (from `default`, else the type's default), the
//! `fmi_export::params::Variables` impl (declaration, read and checks, all
//! in field order) and a `pub const FIELD: &str` with each scalar's name
//! relative to the prefix, for the messages of `validate`.

use proc_macro::TokenStream;
use proc_macro2::TokenStream as Tokens;
use quote::{format_ident, quote};
use syn::{parse_macro_input, Data, DeriveInput, Expr, Fields, LitStr, Path};

#[proc_macro_derive(Variables, attributes(var, vars))]
pub fn derive_variables(input: TokenStream) -> TokenStream {
    let input = parse_macro_input!(input as DeriveInput);
    match expand(&input) {
        Ok(t) => t.into(),
        Err(e) => e.to_compile_error().into(),
    }
}

/// What one field's `#[var(..)]` says.
#[derive(Default)]
struct FieldSpec {
    name: Option<LitStr>,
    unit: Option<LitStr>,
    default: Option<Expr>,
    min: Option<Expr>,
    max: Option<Expr>,
    tunable: bool,
    check: Option<Path>,
    nested: bool,
    prefix: Option<LitStr>,
    label: Option<LitStr>,
    names: Option<Expr>,
    description: Option<LitStr>,
}

fn field_spec(f: &syn::Field) -> syn::Result<FieldSpec> {
    let mut s = FieldSpec::default();
    for attr in f.attrs.iter().filter(|a| a.path().is_ident("var")) {
        attr.parse_nested_meta(|m| {
            let key = m
                .path
                .get_ident()
                .map(|i| i.to_string())
                .unwrap_or_default();
            match key.as_str() {
                "name" => s.name = Some(m.value()?.parse()?),
                "unit" => s.unit = Some(m.value()?.parse()?),
                "default" => s.default = Some(m.value()?.parse()?),
                "min" => s.min = Some(m.value()?.parse()?),
                "max" => s.max = Some(m.value()?.parse()?),
                "check" => s.check = Some(m.value()?.parse()?),
                "prefix" => s.prefix = Some(m.value()?.parse()?),
                "label" => s.label = Some(m.value()?.parse()?),
                "names" => s.names = Some(m.value()?.parse()?),
                "description" => s.description = Some(m.value()?.parse()?),
                "tunable" => s.tunable = true,
                "nested" => s.nested = true,
                _ => return Err(m.error("unknown key of #[var(..)]")),
            }
            Ok(())
        })?;
    }
    Ok(s)
}

/// The doc comment, lines trimmed and joined by one space.
fn doc_text(attrs: &[syn::Attribute]) -> String {
    let mut lines = Vec::new();
    for a in attrs.iter().filter(|a| a.path().is_ident("doc")) {
        if let syn::Meta::NameValue(nv) = &a.meta {
            if let Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(s),
                ..
            }) = &nv.value
            {
                let t = s.value().trim().to_string();
                if !t.is_empty() {
                    lines.push(t);
                }
            }
        }
    }
    lines.join(" ")
}

struct StructSpec {
    validate: Option<Path>,
    custom_default: bool,
}

fn struct_spec(input: &DeriveInput) -> syn::Result<StructSpec> {
    let mut s = StructSpec {
        validate: None,
        custom_default: false,
    };
    for attr in input.attrs.iter().filter(|a| a.path().is_ident("vars")) {
        attr.parse_nested_meta(|m| {
            if m.path.is_ident("validate") {
                s.validate = Some(m.value()?.parse()?);
            } else if m.path.is_ident("custom_default") {
                s.custom_default = true;
            } else {
                return Err(m.error("unknown key of #[vars(..)]"));
            }
            Ok(())
        })?;
    }
    Ok(s)
}

fn expand(input: &DeriveInput) -> syn::Result<Tokens> {
    let ident = &input.ident;
    let Data::Struct(data) = &input.data else {
        return Err(syn::Error::new_spanned(ident, "Variables needs a struct"));
    };
    let Fields::Named(fields) = &data.fields else {
        return Err(syn::Error::new_spanned(
            ident,
            "Variables needs named fields",
        ));
    };
    let st = struct_spec(input)?;
    let root = quote!(::fmi_export::params);
    let (mut declare, mut read, mut check, mut defaults, mut consts, mut idents) =
        (vec![], vec![], vec![], vec![], vec![], vec![]);
    for f in &fields.named {
        let fid = f.ident.clone().expect("named field");
        let ty = &f.ty;
        let s = field_spec(f)?;
        idents.push(fid.clone());
        defaults.push(match &s.default {
            Some(e) => quote!(#fid: ::core::convert::Into::into(#e)),
            None => quote!(#fid: ::core::default::Default::default()),
        });
        if s.nested {
            let prefix = s.prefix.as_ref().map(|p| p.value()).unwrap_or_default();
            if let Some(names) = &s.names {
                declare.push(quote! {
                    for (x, n) in self.#fid.iter().zip(#names) {
                        #root::Variables::declare_in(x, d, &scope.nested(#prefix, n, n));
                    }
                });
                read.push(quote! {
                    let mut #fid: #ty = ::core::default::Default::default();
                    for (x, n) in #fid.iter_mut().zip(#names) {
                        *x = #root::Variables::read_in(c, &scope.nested(#prefix, n, n))?;
                    }
                });
                check.push(quote! {
                    for (x, n) in self.#fid.iter().zip(#names) {
                        #root::Variables::check_in(x, &scope.nested(#prefix, n, n))?;
                    }
                });
            } else {
                let label = match &s.label {
                    Some(l) => quote!(#l),
                    None => quote!(scope.label()),
                };
                declare.push(quote! {
                    #root::Variables::declare_in(&self.#fid, d, &scope.nested(#prefix, "", #label));
                });
                read.push(quote! {
                    let #fid = #root::Variables::read_in(c, &scope.nested(#prefix, "", #label))?;
                });
                check.push(quote! {
                    #root::Variables::check_in(&self.#fid, &scope.nested(#prefix, "", #label))?;
                });
            }
            continue;
        }
        let Some(name) = &s.name else {
            return Err(syn::Error::new_spanned(
                &fid,
                "a scalar field needs #[var(name = \"..\")] (or `nested`)",
            ));
        };
        let desc = match &s.description {
            Some(d) => d.value(),
            None => doc_text(&f.attrs),
        };
        let unit = s.unit.as_ref().map(|u| u.value()).unwrap_or_default();
        let opt = |e: &Option<Expr>| match e {
            Some(e) => quote!(::core::option::Option::Some((#e) as f64)),
            None => quote!(::core::option::Option::None),
        };
        let (min, max, tunable) = (opt(&s.min), opt(&s.max), s.tunable);
        let cname = format_ident!("{}", fid.to_string().to_uppercase());
        consts.push(quote! {
            #[doc = concat!("Name of `", stringify!(#fid), "` under the enclosing prefix.")]
            pub const #cname: &'static str = #name;
        });
        declare.push(quote! {
            if scope.declares(<#ty as #root::Scalar>::KIND) {
                let name = scope.name(#name);
                let description = scope.describe(#desc);
                #root::Scalar::declare(&self.#fid, d, &#root::Spec {
                    name: &name,
                    description: &description,
                    unit: #unit,
                    min: #min,
                    max: #max,
                    tunable: #tunable,
                });
            }
        });
        read.push(quote! {
            let #fid = <#ty as #root::Scalar>::read(c, scope, #name)?;
        });
        if let Some(chk) = &s.check {
            check.push(quote! {
                if let ::core::result::Result::Err(why) = #chk(::core::clone::Clone::clone(&self.#fid)) {
                    return ::core::result::Result::Err(::std::format!(
                        "{} = {}: {}", scope.name(#name), self.#fid, why
                    ));
                }
            });
        }
    }
    if let Some(v) = &st.validate {
        check.push(quote!(#v(self, scope)?;));
    }
    let default_impl = if st.custom_default {
        quote!()
    } else {
        quote! {
            impl ::core::default::Default for #ident {
                fn default() -> Self {
                    #ident { #(#defaults),* }
                }
            }
        }
    };
    Ok(quote! {
        #default_impl
        impl #ident {
            #(#consts)*
        }
        #[automatically_derived]
        #[allow(clippy::unnecessary_cast)]
        impl #root::Variables for #ident {
            fn declare_in(&self, d: &mut ::fmi_export::Declarations, scope: &#root::Scope<'_>) {
                #(#declare)*
            }
            fn read_in(
                c: &mut #root::Cursor<'_>,
                scope: &#root::Scope<'_>,
            ) -> ::core::result::Result<Self, ::std::string::String> {
                #(#read)*
                ::core::result::Result::Ok(#ident { #(#idents),* })
            }
            fn check_in(&self, scope: &#root::Scope<'_>) -> ::core::result::Result<(), ::std::string::String> {
                #(#check)*
                ::core::result::Result::Ok(())
            }
        }
    })
}
