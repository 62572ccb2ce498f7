//! TypeScript declarations of the JS API, generated from the Rust structs.
//!
//! Every serde struct and enum of the API derives `ts_rs::TS` in test builds only
//! (`#[cfg_attr(test, derive(ts_rs::TS))]`; ts-rs is a dev-dependency, the library does not
//! depend on it). The unit test below collects the declarations of the API's input and output
//! types and of everything they contain into `src/api/generated/typescript.d.ts`, which `src/wasm.rs`
//! includes as wasm-bindgen's `typescript_custom_section`; the bindings name those types in
//! their signatures (`modal(params: Params): ModalResult`). Fields that the binding hands out
//! as `Float64Array` are declared so (`#[ts(type = "Float64Array")]`).
//!
//! The test fails when the committed file is out of date; `UPDATE_TS=1 cargo test --lib
//! typescript` rewrites it.

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;
    use ts_rs::{TypeVisitor, TS};

    /// Declarations by name, with their dependencies, recursively.
    struct Collect {
        decls: BTreeMap<String, String>,
    }

    impl TypeVisitor for Collect {
        fn visit<T: TS + 'static + ?Sized>(&mut self) {
            if T::output_path().is_none() {
                return; // a primitive or a built-in
            }
            let name = T::ident();
            let decl = T::decl();
            if let Some(old) = self.decls.get(&name) {
                assert_eq!(old, &decl, "two Rust types are declared as {name} in TypeScript: rename one (#[ts(rename = ...)])");
                return;
            }
            self.decls.insert(name, decl);
            T::visit_dependencies(self);
        }
    }

    pub fn declarations() -> String {
        use crate::api::{self, cases, configuration as cfg, internal, periodic, tongue};
        let mut c = Collect { decls: BTreeMap::new() };
        c.visit::<crate::model::Params>();
        c.visit::<api::ModalResult>();
        c.visit::<api::NonlinearityOptions>();
        c.visit::<api::NonlinearityResult>();
        c.visit::<api::BackboneOptions>();
        c.visit::<api::BackboneResult>();
        c.visit::<api::PrimaryOptions>();
        c.visit::<api::PrimaryResult>();
        c.visit::<api::FoldLociOptions>();
        c.visit::<api::FoldLociResult>();
        c.visit::<api::TimeSweepOptions>();
        c.visit::<api::loads::TimeSweepResult>();
        c.visit::<api::RollerLoadOptions>();
        c.visit::<api::claims::PaperClaimsOptions>();
        c.visit::<api::claims::PaperClaimsResult>();
        c.visit::<api::load::ModalForcesOptions>();
        c.visit::<api::load::ModalForcesResult>();
        c.visit::<api::RollerLoadResult>();
        c.visit::<crate::integrator::sweep::Progress>();
        c.visit::<internal::InternalOptions>();
        c.visit::<internal::InternalResult>();
        c.visit::<internal::InternalPreset>();
        c.visit::<cfg::ConfigurationOptions>();
        c.visit::<cfg::ConfigurationResult>();
        c.visit::<cfg::PrimaryConfigurationOptions>();
        c.visit::<cfg::PrimaryConfigurationResult>();
        c.visit::<periodic::PeriodicOptions>();
        c.visit::<periodic::PeriodicResult>();
        c.visit::<periodic::PeriodicProgress>();
        c.visit::<tongue::TongueOptions>();
        c.visit::<tongue::TongueResult>();
        c.visit::<tongue::TongueProgress>();
        c.visit::<cases::CaseStudy>();
        c.visit::<api::FitDampingOptions>();
        c.visit::<api::FitDampingResult>();
        let mut out = String::from(
            "// Generated from the Rust structs by src/api/typescript.rs (ts-rs); do not edit.\n\
             // `UPDATE_TS=1 cargo test --lib typescript` rewrites it.\n",
        );
        for (name, decl) in &c.decls {
            let _ = name;
            out.push_str("export ");
            out.push_str(decl.trim());
            out.push('\n');
        }
        out
    }

    #[test]
    fn typescript_declarations_are_up_to_date() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/api/generated/typescript.d.ts");
        let now = declarations();
        if std::env::var("UPDATE_TS").as_deref() == Ok("1") {
            std::fs::write(path, &now).unwrap();
        }
        let committed = std::fs::read_to_string(path).unwrap_or_default();
        assert!(committed == now, "src/api/generated/typescript.d.ts is out of date: run UPDATE_TS=1 cargo test --lib typescript");
    }
}
