//! Every WGSL entry shader composes and passes naga's parser and validator.

use sgltc::gpu::shader;

#[test]
fn entry_shaders_validate_with_naga() {
    for entry in shader::ENTRY_POINTS {
        let code = shader::compose(entry).unwrap_or_else(|e| panic!("{entry}: {e}"));
        let module = naga::front::wgsl::parse_str(&code)
            .unwrap_or_else(|e| panic!("{entry} does not parse:\n{}", e.emit_to_string(&code)));
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
            .validate(&module)
            .unwrap_or_else(|e| panic!("{entry} does not validate:\n{}", e.emit_to_string(&code)));
    }
}

#[test]
fn every_module_is_used_by_some_entry() {
    let composed: Vec<String> = shader::ENTRY_POINTS.iter().map(|e| shader::compose(e).unwrap()).collect();
    for (name, _) in shader::MODULES {
        let marker = format!("// ---- module {name} ----");
        assert!(composed.iter().any(|c| c.contains(&marker)), "module {name} is not imported by any entry shader");
    }
}
