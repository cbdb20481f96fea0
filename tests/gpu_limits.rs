//! WebGPU's default limits: a browser grants no more than these unless the page asks, and a
//! page cannot count on more (at most 8 storage buffers and 16 sampled textures per shader
//! stage, 4 bind groups, 128 MiB storage bindings). On a device created with exactly
//! `wgpu::Limits::default()` — WebGPU's defaults — every pipeline sgltc builds (the renderer's
//! passes, the batch kernels, the viewer's error view) must be created and run without a
//! validation error; wgpu checks each pipeline layout against the device's limits.

mod common;
use glam::DVec3;
use sgltc::gpu::batch::BatchIntegrator;
use sgltc::gpu::Gpu;
use sgltc::math::method::Method;
use sgltc::math::polygon::Case;
use sgltc::math::sg_table::SgTable;
use sgltc::render::{IndirectScale, Mode, Output, Settings};
use sgltc::scene::default_scene;

#[test]
fn every_pipeline_fits_webgpu_default_limits() {
    let found = common::gpu();
    let limits = wgpu::Limits::default();
    assert_eq!(limits.max_storage_buffers_per_shader_stage, 8, "WebGPU's default");
    let (device, queue) = pollster::block_on(found.adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("WebGPU default limits"),
        required_limits: limits,
        ..Default::default()
    }))
    .unwrap_or_else(|e| panic!("a device with WebGPU's default limits on {}: {e}", found.describe()));
    let gpu = Gpu::from_device(found.adapter.clone(), device, queue);
    let mut r = common::renderer(&gpu, default_scene::load().unwrap(), 32, 24);
    for mode in Mode::ALL {
        for (cull, indirect_scale) in [(None, IndirectScale::Full), (Some(1e-3), IndirectScale::Half)] {
            let s = Settings {
                cull,
                indirect_scale,
                reference_samples_per_frame: 1,
                ..common::settings(mode, Output::Full)
            };
            r.render_converged(&s, 1).unwrap_or_else(|e| panic!("{} {cull:?}: {e}", mode.name()));
            let image = r.read_hdr().unwrap();
            assert!(image.rgb.iter().flatten().all(|v| v.is_finite()), "{}: finite pixels", mode.name());
        }
    }
    let table = SgTable::embedded().unwrap();
    let batch = BatchIntegrator::new(&gpu, &table).unwrap();
    let triangle = Case {
        lambda: 20.0,
        axis: DVec3::Z,
        vertices: vec![DVec3::new(-0.2, -0.2, 1.0), DVec3::new(0.3, -0.1, 1.0), DVec3::new(0.0, 0.3, 1.0)],
    };
    for method in Method::ALL {
        let run = batch.run(&gpu, method, std::slice::from_ref(&triangle)).unwrap();
        assert!(run.values[0].is_finite() && run.values[0] > 0.0, "{method:?}: {:?}", run.values);
    }
    sgltc::app::error_view::ErrorView::new(&gpu, 32, 24).unwrap();
    gpu.wait().unwrap();
}
