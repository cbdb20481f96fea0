//! The side panel: every control of the viewer, and what the last frame cost.

use super::options::ViewOutput;
use super::{lobe_plot, CaptureUse, ViewerApp};
use crate::render::{IndirectScale, Mode};

fn mode_label(m: Mode) -> &'static str {
    match m {
        Mode::Ltc => "ltc (the paper)",
        Mode::Taylor => "taylor (best)",
        Mode::Exact => "exact",
        Mode::Reference => "reference (progressive)",
    }
}

fn mode_combo(ui: &mut egui::Ui, id: &str, mode: &mut Mode) {
    egui::ComboBox::from_id_salt(id).selected_text(mode_label(*mode)).show_ui(ui, |ui| {
        for m in Mode::ALL {
            ui.selectable_value(mode, m, mode_label(m));
        }
    });
}

fn color(ui: &mut egui::Ui, v: &mut glam::Vec3) {
    let mut rgb = v.to_array();
    if ui.color_edit_button_rgb(&mut rgb).changed() {
        *v = glam::Vec3::from_array(rgb);
    }
}

impl ViewerApp {
    pub(super) fn panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("sgltc");
        if let Some(f) = &self.fatal {
            ui.colored_label(egui::Color32::LIGHT_RED, f);
            return;
        }
        let Some(vp) = &self.viewport else { return };
        ui.label(format!("adapter: {}", super::adapter_label(&vp.gpu)));
        ui.label(format!("scene: {}", self.scene_label));
        if !self.message.is_empty() {
            ui.colored_label(egui::Color32::from_rgb(240, 200, 120), &self.message);
        }
        self.scene_section(ui);
        self.render_section(ui);
        self.frame_section(ui);
        self.light_section(ui);
        self.material_section(ui);
        egui::CollapsingHeader::new("SG and its LTC fits").default_open(true).show(ui, |ui| {
            if let Some(vp) = &self.viewport {
                lobe_plot::show(ui, vp.table(), &mut self.controls.plot_lambda);
            }
        });
        self.screenshot_section(ui);
    }

    fn scene_section(&mut self, ui: &mut egui::Ui) {
        ui.separator();
        ui.horizontal(|ui| {
            #[cfg(not(target_arch = "wasm32"))]
            {
                let label = if self.picker.is_open() { "Open… (dialog open)" } else { "Open model or scene…" };
                if ui.button(label).clicked() {
                    self.picker.open(ui.ctx());
                }
            }
            if ui.button("Reset camera").clicked() {
                if let Some(vp) = &self.viewport {
                    self.controls.orbit = super::orbit::Orbit::from_camera(&vp.scene().camera);
                }
            }
        });
        #[cfg(not(target_arch = "wasm32"))]
        ui.horizontal(|ui| {
            ui.add(
                egui::TextEdit::singleline(&mut self.path_text)
                    .hint_text("path to .obj, .glb, .gltf or .json")
                    .desired_width(200.0),
            );
            if ui.button("Load").clicked() && !self.path_text.trim().is_empty() {
                let path = std::path::PathBuf::from(self.path_text.trim());
                self.load_scene(super::scene_input::from_path(&path));
            }
        });
        ui.small("Or drop an .obj with its .mtl files, a .glb or a .gltf (and a scene .json) on the window.");
        ui.small("Drag: orbit · right/shift-drag: pan · wheel: zoom · double-click: reset");
    }

    fn render_section(&mut self, ui: &mut egui::Ui) {
        ui.separator();
        let c = &mut self.controls;
        egui::Grid::new("render_grid").num_columns(2).show(ui, |ui| {
            ui.label("mode");
            mode_combo(ui, "mode", &mut c.mode);
            ui.end_row();
            ui.label("output");
            egui::ComboBox::from_id_salt("output").selected_text(c.output.name()).show_ui(ui, |ui| {
                for o in ViewOutput::ALL {
                    let label = if o == ViewOutput::Error { "error |a − b|" } else { o.name() };
                    ui.selectable_value(&mut c.output, o, label);
                }
            });
            ui.end_row();
            if c.output == ViewOutput::Error {
                ui.label("against");
                mode_combo(ui, "reference", &mut c.error_reference);
                ui.end_row();
                ui.label("error scale");
                ui.add(egui::Slider::new(&mut c.error_scale, 1e-4..=10.0).logarithmic(true));
                ui.end_row();
            }
            ui.label("exposure");
            ui.add(egui::Slider::new(&mut c.exposure, 0.05..=50.0).logarithmic(true));
            ui.end_row();
            ui.label("size");
            ui.horizontal(|ui| {
                ui.add(egui::DragValue::new(&mut c.width).range(16..=4096).suffix(" px"));
                ui.label("×");
                ui.add(egui::DragValue::new(&mut c.height).range(16..=4096).suffix(" px"));
            });
            ui.end_row();
            ui.label("");
            ui.horizontal(|ui| {
                for (w, h) in [(160, 120), (320, 240), (512, 512), (640, 480)] {
                    if ui.small_button(format!("{w}×{h}")).clicked() {
                        (c.width, c.height) = (w, h);
                    }
                }
            });
            ui.end_row();
            ui.label("");
            ui.checkbox(&mut c.fit_to_view, "scale the image to the window");
            ui.end_row();
            ui.label("cost");
            ui.horizontal(|ui| {
                let mut on = c.cull.is_some();
                if ui.checkbox(&mut on, "hierarchy cut, ε").changed() {
                    c.cull = on.then_some(crate::render::settings::DEFAULT_CULL);
                }
                if let Some(e) = &mut c.cull {
                    ui.add(egui::Slider::new(e, 1e-5..=0.1).logarithmic(true));
                }
            });
            ui.end_row();
            ui.label("");
            let mut half = c.indirect_scale == IndirectScale::Half;
            if ui.checkbox(&mut half, "half-resolution indirect").changed() {
                c.indirect_scale = if half { IndirectScale::Half } else { IndirectScale::Full };
            }
            ui.end_row();
            ui.label("");
            ui.checkbox(&mut c.visibility, "visibility")
                .on_hover_text("what stands between reflector and receiver casts its shadow: rays in the reference, a ratio of traced shadowed to unshadowed light for the SG modes");
            ui.end_row();
            if c.mode == Mode::Reference || c.error_reference == Mode::Reference || c.visibility {
                ui.label("samples/frame");
                ui.add(egui::Slider::new(&mut c.samples_per_frame, 1..=256).logarithmic(true));
                ui.end_row();
                ui.label("stop at (spp)");
                ui.add(egui::Slider::new(&mut c.reference_cap, 16..=65536).logarithmic(true));
                ui.end_row();
            }
        });
        if let (ViewOutput::Error, Some(vp)) = (self.controls.output, &self.viewport) {
            match vp.error_rmse {
                Some((rmse, rel)) => ui.label(format!("RMSE {rmse:.3e}, relative {rel:.3e} (indirect)")),
                None => ui.label("|a − b| of the indirect light, mean over channels (inferno map)"),
            };
        }
    }

    fn frame_section(&mut self, ui: &mut egui::Ui) {
        ui.separator();
        let Some(vp) = &self.viewport else { return };
        let (w, h) = vp.size();
        ui.label(format!("{w}×{h}, {} reflector triangles", vp.reflector_count()));
        match vp.last {
            Some(t) if t.renders == 0 => {
                ui.label(format!("last step {:.1} ms (display transform / colouring only)", t.wall * 1e3));
            }
            Some(t) => {
                let gpu = match t.gpu {
                    Some(g) => format!(" · GPU {:.1} ms", g * 1e3),
                    None if cfg!(target_arch = "wasm32") => " (submit → done)".to_string(),
                    None => " · GPU n/a (no timestamps)".to_string(),
                };
                let renders = if t.renders > 1 { format!(" ({} renders)", t.renders) } else { String::new() };
                ui.label(format!("frame {:.1} ms{gpu}{renders}", t.wall * 1e3));
            }
            None => {
                ui.label("frame: –");
            }
        }
        let c = &self.controls;
        let progressive =
            c.mode == Mode::Reference || (c.output == ViewOutput::Error && c.error_reference == Mode::Reference);
        if progressive {
            ui.label(format!("reference: {} / {} samples per pixel", vp.reference_samples(), c.reference_cap));
        } else if c.visibility {
            ui.label(format!("visibility: {} / {} samples per pixel", vp.reference_samples(), c.reference_cap));
        }
        let u = vp.uploads();
        ui.small(format!(
            "buffer uploads: geometry {}, reflectors {}, materials {}, lights {}",
            u.geometry, u.reflectors, u.materials, u.lights
        ));
    }

    fn light_section(&mut self, ui: &mut egui::Ui) {
        let extent = self.viewport.as_ref().map(|v| v.extent()).unwrap_or(1.0);
        egui::CollapsingHeader::new("Lights").default_open(true).show(ui, |ui| {
            for (i, l) in self.controls.lights.iter_mut().enumerate() {
                ui.push_id(i, |ui| {
                    ui.horizontal(|ui| {
                        ui.label(format!("light {}", i + 1));
                        color(ui, &mut l.color);
                    });
                    ui.horizontal(|ui| {
                        let speed = extent as f64 * 0.005;
                        ui.add(egui::DragValue::new(&mut l.position.x).speed(speed).prefix("x ").max_decimals(2));
                        ui.add(egui::DragValue::new(&mut l.position.y).speed(speed).prefix("y ").max_decimals(2));
                        ui.add(egui::DragValue::new(&mut l.position.z).speed(speed).prefix("z ").max_decimals(2));
                    });
                    let top = (l.intensity * 10.0).max(100.0);
                    ui.add(egui::Slider::new(&mut l.intensity, 0.0..=top).logarithmic(true).text("intensity"));
                });
            }
        });
    }

    fn material_section(&mut self, ui: &mut egui::Ui) {
        let extent = self.viewport.as_ref().map(|v| v.extent()).unwrap_or(1.0);
        egui::CollapsingHeader::new("Materials and reflectors").default_open(false).show(ui, |ui| {
            let c = &mut self.controls;
            ui.add(
                egui::Slider::new(&mut c.reflector_edge, extent / 200.0..=extent / 2.0)
                    .logarithmic(true)
                    .text("reflector edge"),
            );
            ui.add(egui::Slider::new(&mut c.contact_levels, 0..=4).text("contact levels"))
                .on_hover_text("Times a reflector piece near another surface is halved again");
            for (i, m) in c.materials.iter_mut().enumerate() {
                let role = if c.reflector_material.get(i).copied().unwrap_or(false) { "reflector" } else { "receiver" };
                ui.push_id(i, |ui| {
                    ui.horizontal(|ui| {
                        ui.label(format!("{} ({role})", m.name));
                    });
                    ui.horizontal(|ui| {
                        ui.label("albedo");
                        color(ui, &mut m.albedo);
                        ui.label("F0");
                        color(ui, &mut m.f0);
                    });
                    ui.add(egui::Slider::new(&mut m.roughness, 0.02..=1.0).logarithmic(true).text("roughness"));
                });
            }
        });
    }

    fn screenshot_section(&mut self, ui: &mut egui::Ui) {
        ui.separator();
        ui.horizontal(|ui| {
            #[cfg(not(target_arch = "wasm32"))]
            ui.add(egui::TextEdit::singleline(&mut self.shot_path).desired_width(160.0));
            let busy = self.capture.pending();
            if ui.add_enabled(!busy, egui::Button::new("Screenshot")).clicked() {
                self.capture_use = Some(CaptureUse::User(std::path::PathBuf::from(self.shot_path.trim())));
                self.capture.request(ui.ctx());
            }
        });
    }
}
