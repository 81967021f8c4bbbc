//! Translates the GPU renderer's WGSL into GLSL ES 3.00 for WebGL2 at build
//! time, one file per entry point in OUT_DIR. `render/webgl.rs` draws with
//! it straight onto the canvas (WGSL's clip space is GL's, y up, so no flip),
//! and WebGPU takes the WGSL as it is: the page ships no shader translator.

use naga::back::glsl;
use naga::valid::{Capabilities, ValidationFlags, Validator};

const SHADER: &str = "src/render/capsule.wgsl";
const ENTRY_POINTS: [(&str, naga::ShaderStage); 4] = [
    ("capsule_vs", naga::ShaderStage::Vertex),
    ("capsule_fs", naga::ShaderStage::Fragment),
    ("fill_vs", naga::ShaderStage::Vertex),
    ("fill_fs", naga::ShaderStage::Fragment),
];

fn main() {
    println!("cargo:rerun-if-changed={SHADER}");
    println!("cargo:rerun-if-changed=build.rs");
    let source = std::fs::read_to_string(SHADER).expect("read the shader");
    let module = naga::front::wgsl::parse_str(&source).unwrap_or_else(|e| panic!("{}", e.emit_to_string(&source)));
    let info = Validator::new(ValidationFlags::all(), Capabilities::empty())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(&source)));
    let mut binding_map = glsl::BindingMap::default();
    binding_map.insert(naga::ResourceBinding { group: 0, binding: 0 }, 0);
    let options = glsl::Options {
        version: glsl::Version::Embedded { version: 300, is_webgl: true },
        writer_flags: glsl::WriterFlags::FORCE_POINT_SIZE,
        binding_map,
        zero_initialize_workgroup_memory: true,
    };
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    for (entry, stage) in ENTRY_POINTS {
        let pipeline = glsl::PipelineOptions { shader_stage: stage, entry_point: entry.into(), multiview: None };
        let policies = naga::proc::BoundsCheckPolicies::default();
        let mut text = String::new();
        glsl::Writer::new(&mut text, &module, &info, &options, &pipeline, policies)
            .and_then(|mut w| w.write())
            .unwrap_or_else(|e| panic!("{SHADER}: {entry} to GLSL: {e}"));
        std::fs::write(out.join(format!("{entry}.glsl")), text).expect("write the GLSL");
    }
}
