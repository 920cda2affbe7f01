//! `#[derive(Variables)]`: an FMU's parameters, inputs or outputs declared once, as a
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
//! `fmi_export::params::IntEnum`), an array of scalars named by a list
//! (`names`; `{label}` in the description reads `labels[i]`, else the
//! name), a nested struct that derives `Variables` (`nested`, its names
//! under `prefix`), an array of them named by a list (`nested, names`:
//! element `i` is under `prefix.names[i]`, and `{label}` in its descriptions
//! reads `names[i]`) or an indexed array (`nested, indexed`: element `i` is
//! under `prefix[i]`, from 1, and `{i}` in its descriptions reads `i`). The
//! field's doc comment is the description unless `description = ".."` is
//! given. Scalar keys: `name` (under the enclosing prefix), `unit`,
//! `default`, `min`, `max`, `tunable`, `check` (a `fn(T) -> Result<(),
//! String>`; its error `why` becomes `"<full name> = <value>: <why>"`), or
//! `like = Other.field` (the variable `Other` declares in that field: same
//! name, unit, range and description). Struct key: `#[vars(validate =
//! path)]`, a `fn(&Self, &Scope) -> Result<(), String>` for what a range
//! cannot say, and `#[vars(custom_default)]` when the struct writes its own
//! `Default`. Whether the fields are parameters, inputs or outputs is the
//! declaring `fmi_export::Block`'s choice.
//!
//! Generated: `Default` (from `default`, else the type's default), the
//! `fmi_export::params::Variables` impl (declaration, read, write and
//! checks, all in field order), and for each scalar a `pub const FIELD:
//! &str` with its name relative to the prefix, for the messages of
//! `validate`, and the hidden `__var_field()` that `like` reads.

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
    labels: Option<Expr>,
    indexed: bool,
    like: Option<syn::ExprField>,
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
                "labels" => s.labels = Some(m.value()?.parse()?),
                "like" => s.like = Some(m.value()?.parse()?),
                "indexed" => s.indexed = true,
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

/// The generated code of one field, by generated function.
#[derive(Default)]
struct Parts {
    declare: Vec<Tokens>,
    read: Vec<Tokens>,
    check: Vec<Tokens>,
    write: Vec<Tokens>,
    items: Vec<Tokens>,
}

fn root() -> Tokens {
    quote!(::fmi_export::params)
}

/// A nested struct, an array of them named by `names`, or an `indexed`
/// array (element `i` under `prefix[i]`, from 1).
fn nested(p: &mut Parts, fid: &syn::Ident, ty: &syn::Type, s: &FieldSpec) {
    let root = root();
    let prefix = s.prefix.as_ref().map(|p| p.value()).unwrap_or_default();
    let label = match &s.label {
        Some(l) => quote!(#l),
        None => quote!(scope.label()),
    };
    let (iter, iter_mut, sub) = if let Some(names) = &s.names {
        (
            quote!(self.#fid.iter().zip(#names)),
            quote!(#fid.iter_mut().zip(#names)),
            quote!(scope.nested(#prefix, n, n)),
        )
    } else if s.indexed {
        (
            quote!(self.#fid.iter().zip(1usize..)),
            quote!(#fid.iter_mut().zip(1usize..)),
            quote!(scope.indexed(#prefix, n, #label)),
        )
    } else {
        let sub = quote!(scope.nested(#prefix, "", #label));
        p.declare
            .push(quote!(#root::Variables::declare_in(&self.#fid, d, &#sub);));
        p.read
            .push(quote!(let #fid = #root::Variables::read_in(c, &#sub)?;));
        p.check
            .push(quote!(#root::Variables::check_in(&self.#fid, &#sub)?;));
        p.write
            .push(quote!(#root::Variables::write_in(&self.#fid, w);));
        return;
    };
    p.declare.push(quote! {
        for (x, n) in #iter { #root::Variables::declare_in(x, d, &#sub); }
    });
    p.read.push(quote! {
        let mut #fid: #ty = ::core::array::from_fn(|_| ::core::default::Default::default());
        for (x, n) in #iter_mut { *x = #root::Variables::read_in(c, &#sub)?; }
    });
    p.check.push(quote! {
        for (x, n) in #iter { #root::Variables::check_in(x, &#sub)?; }
    });
    p.write.push(quote! {
        for x in self.#fid.iter() { #root::Variables::write_in(x, w); }
    });
}

/// What a scalar's declaration says: name, description, unit, range and
/// tunability, as expressions (a `like` field reads another's).
struct ScalarInfo {
    name: Tokens,
    desc: Tokens,
    unit: Tokens,
    min: Tokens,
    max: Tokens,
    tunable: Tokens,
}

fn scalar_info(f: &syn::Field, s: &FieldSpec) -> syn::Result<ScalarInfo> {
    if let Some(like) = &s.like {
        let base = &like.base;
        let syn::Member::Named(member) = &like.member else {
            return Err(syn::Error::new_spanned(like, "like = Struct.field"));
        };
        let info = format_ident!("__var_{}", member);
        let v = quote!(#base::#info());
        return Ok(ScalarInfo {
            name: quote!(#v.name),
            desc: quote!(#v.description),
            unit: quote!(#v.unit),
            min: quote!(#v.min),
            max: quote!(#v.max),
            tunable: quote!(#v.tunable),
        });
    }
    let name = match (&s.name, &s.names) {
        (Some(n), _) => n.value(),
        // An array: its elements' names are `names`.
        (None, Some(_)) => String::new(),
        (None, None) => {
            return Err(syn::Error::new_spanned(
                f,
                "a scalar field needs #[var(name = \"..\")], `names`, `like` or `nested`",
            ))
        }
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
    let tunable = s.tunable;
    Ok(ScalarInfo {
        name: quote!(#name),
        desc: quote!(#desc),
        unit: quote!(#unit),
        min: opt(&s.min),
        max: opt(&s.max),
        tunable: quote!(#tunable),
    })
}

/// One scalar variable, or an array of them named by `names` (`{label}`
/// in the description reads `labels[i]`, else the name).
fn scalar(p: &mut Parts, f: &syn::Field, fid: &syn::Ident, s: &FieldSpec) -> syn::Result<()> {
    let root = root();
    let ty = &f.ty;
    let ScalarInfo {
        name,
        desc,
        unit,
        min,
        max,
        tunable,
    } = scalar_info(f, s)?;
    let declare_one = |x: Tokens, name: Tokens, desc: Tokens| {
        quote! {
            if scope.declares(#root::kind_of(#x)) {
                let name = scope.name(#name);
                let description = scope.describe(#desc);
                #root::Scalar::declare(#x, d, &#root::Spec {
                    name: &name,
                    description: &description,
                    unit: #unit,
                    min: #min,
                    max: #max,
                    tunable: #tunable,
                    causality: scope.causality(),
                });
            }
        }
    };
    let check_one = |x: Tokens, name: Tokens| match &s.check {
        Some(chk) => quote! {
            if let ::core::result::Result::Err(why) = #chk(::core::clone::Clone::clone(#x)) {
                return ::core::result::Result::Err(::std::format!(
                    "{} = {}: {}", scope.name(#name), #x, why
                ));
            }
        },
        None => quote!(),
    };
    if let Some(names) = &s.names {
        let label = match &s.labels {
            Some(l) => quote!((#l)[i]),
            None => quote!(n),
        };
        let one = declare_one(
            quote!(x),
            quote!(n),
            quote!(&::std::string::String::from(#desc).replace("{label}", #label)),
        );
        let chk = check_one(quote!(x), quote!(n));
        p.declare.push(quote! {
            for (i, (x, n)) in self.#fid.iter().zip(#names).enumerate() { let _ = i; #one }
        });
        p.read.push(quote! {
            let mut #fid: #ty = ::core::array::from_fn(|_| ::core::default::Default::default());
            for (x, n) in #fid.iter_mut().zip(#names) { *x = #root::Scalar::read(c, scope, n)?; }
        });
        p.check
            .push(quote!(for (x, n) in self.#fid.iter().zip(#names) { #chk }));
        p.write
            .push(quote!(for x in self.#fid.iter() { #root::Scalar::write(x, w); }));
        return Ok(());
    }
    p.declare
        .push(declare_one(quote!(&self.#fid), name.clone(), desc.clone()));
    p.read
        .push(quote!(let #fid = <#ty as #root::Scalar>::read(c, scope, #name)?;));
    p.check.push(check_one(quote!(&self.#fid), name.clone()));
    p.write.push(quote!(#root::Scalar::write(&self.#fid, w);));
    if s.like.is_none() {
        let cname = format_ident!("{}", fid.to_string().to_uppercase());
        let info = format_ident!("__var_{}", fid);
        p.items.push(quote! {
            #[doc = concat!("Name of `", stringify!(#fid), "` under the enclosing prefix.")]
            pub const #cname: &'static str = #name;
            #[doc(hidden)]
            pub fn #info() -> #root::VarInfo {
                #root::VarInfo { name: #name, description: #desc, unit: #unit, min: #min, max: #max, tunable: #tunable }
            }
        });
    }
    Ok(())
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
    let root = root();
    let mut p = Parts::default();
    let (mut defaults, mut idents) = (vec![], vec![]);
    for f in &fields.named {
        let fid = f.ident.clone().expect("named field");
        let s = field_spec(f)?;
        idents.push(fid.clone());
        defaults.push(match (&s.default, &s.like) {
            (Some(e), _) => quote!(#fid: ::core::convert::Into::into(#e)),
            (None, Some(like)) => {
                let (base, member) = (&like.base, &like.member);
                quote!(#fid: <#base as ::core::default::Default>::default().#member)
            }
            // An array of any length (`Default` stops at 32 elements).
            (None, None) if s.indexed || s.names.is_some() => {
                quote!(#fid: ::core::array::from_fn(|_| ::core::default::Default::default()))
            }
            (None, None) => quote!(#fid: ::core::default::Default::default()),
        });
        if s.nested {
            nested(&mut p, &fid, &f.ty, &s);
        } else {
            scalar(&mut p, f, &fid, &s)?;
        }
    }
    if let Some(v) = &st.validate {
        p.check.push(quote!(#v(self, scope)?;));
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
    let Parts {
        declare,
        read,
        check,
        write,
        items,
    } = p;
    // Each field's read in a block of its own, so that a field called `c`
    // or `scope` (bound as a local by the reads before) shadows nothing.
    let read = read.iter().zip(&idents).map(|(r, fid)| {
        quote! {
            let #fid = {
                let (c, scope) = (&mut *__cursor, __scope);
                #r
                #fid
            };
        }
    });
    Ok(quote! {
        #default_impl
        impl #ident {
            #(#items)*
        }
        #[automatically_derived]
        #[allow(clippy::unnecessary_cast)]
        impl #root::Variables for #ident {
            fn declare_in(&self, d: &mut ::fmi_export::Declarations, scope: &#root::Scope<'_>) {
                #(#declare)*
            }
            fn read_in(
                __cursor: &mut #root::Cursor<'_>,
                __scope: &#root::Scope<'_>,
            ) -> ::core::result::Result<Self, ::std::string::String> {
                #(#read)*
                ::core::result::Result::Ok(#ident { #(#idents),* })
            }
            fn check_in(&self, scope: &#root::Scope<'_>) -> ::core::result::Result<(), ::std::string::String> {
                #(#check)*
                ::core::result::Result::Ok(())
            }
            fn write_in(&self, w: &mut #root::Writer<'_>) {
                #(#write)*
            }
        }
    })
}
