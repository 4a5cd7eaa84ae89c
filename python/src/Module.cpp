// nacre._nacre: the pybind11 binding of python/src/Engine.h. Python objects are converted to plain
// C++ requests first (with the GIL held), then the GIL is released while the engine loads or renders,
// and the pixels come back as numpy arrays that own the engine's buffers (no copy). docs/python.md.
#include "Engine.h"
#include "common/Options.h"
#include "environment/EnvironmentMap.h"
#include "image/Image.h"
#include "scene/Gltf.h"
#include "shading/ShIrradiance.h"

#include <cmath>
#include <numbers>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace py = pybind11;
using namespace nacre;
using nacre::python::Engine;
using nacre::python::LoadedFile;

namespace {

// A numpy array over the buffer the frames were read into: the capsule frees it with the array.
template <class T> py::array arrayOwning(python::Buffer<T>&& buffer, std::vector<py::ssize_t> shape) {
    T* owned = buffer.data.release();
    py::capsule free(owned, [](void* pointer) { delete[] static_cast<T*>(pointer); });
    return py::array_t<T>(shape, owned, free);
}

glm::dmat4 matrixFrom(const py::handle& object, const std::string& what) {
    const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
    if (!array || array.ndim() != 2 || array.shape(0) != 4 || array.shape(1) != 4)
        throw std::invalid_argument(what + " must be a 4x4 matrix");
    glm::dmat4 m;
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) {
            const double value = array.at(row, column);
            if (!std::isfinite(value)) throw std::invalid_argument(what + " has a value that is not finite");
            m[column][row] = value; // glm is column-major
        }
    return m;
}

std::vector<glm::dmat4> matricesFrom(const py::handle& object, const std::string& what) {
    const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
    if (!array || array.ndim() != 3 || array.shape(1) != 4 || array.shape(2) != 4)
        throw std::invalid_argument(what + " must be an N x 4 x 4 array");
    std::vector<glm::dmat4> matrices;
    for (py::ssize_t i = 0; i < array.shape(0); ++i)
        matrices.push_back(matrixFrom(py::array(array[py::int_(i)]), what + "[" + std::to_string(i) + "]"));
    return matrices;
}

glm::dvec3 vectorFrom(const py::handle& object, const std::string& what) {
    const auto values = object.cast<std::vector<double>>();
    if (values.size() != 3) throw std::invalid_argument(what + " must have 3 numbers");
    for (double v : values)
        if (!std::isfinite(v)) throw std::invalid_argument(what + " has a value that is not finite");
    return {values[0], values[1], values[2]};
}

// fx, fy, cx, cy from a 3x3 camera matrix K, a 4-sequence or a dict (with optional width and height,
// which must be the renderer's).
python::Intrinsics intrinsicsFrom(const py::handle& object, int width, int height) {
    python::Intrinsics k;
    if (py::isinstance<py::dict>(object)) {
        const py::dict d = py::reinterpret_borrow<py::dict>(object);
        for (const char* key : {"fx", "fy", "cx", "cy"})
            if (!d.contains(key))
                throw std::invalid_argument(std::string("intrinsics: missing \"") + key + "\"");
        k = {d["fx"].cast<double>(), d["fy"].cast<double>(), d["cx"].cast<double>(), d["cy"].cast<double>()};
        if ((d.contains("width") && d["width"].cast<int>() != width) ||
            (d.contains("height") && d["height"].cast<int>() != height))
            throw std::invalid_argument("intrinsics: the image size is not the renderer's " +
                                        std::to_string(width) + "x" + std::to_string(height));
        return k;
    }
    const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
    if (array && array.ndim() == 2 && array.shape(0) == 3 && array.shape(1) == 3)
        return {array.at(0, 0), array.at(1, 1), array.at(0, 2), array.at(1, 2)};
    const auto values = object.cast<std::vector<double>>();
    if (values.size() != 4)
        throw std::invalid_argument("intrinsics: give K (3x3), (fx, fy, cx, cy) or a dict");
    return {values[0], values[1], values[2], values[3]};
}

// A light from a dict with KHR_lights_punctual's properties (docs/python.md), checked as the loader
// checks a file's.
python::LightRequest lightFrom(const py::handle& object, std::size_t index) {
    const std::string where = "lights[" + std::to_string(index) + "]";
    if (!py::isinstance<py::dict>(object)) throw std::invalid_argument(where + " must be a dict");
    const py::dict d = py::reinterpret_borrow<py::dict>(object);
    static const char* const KNOWN[] = {"type",
                                        "color",
                                        "intensity",
                                        "range",
                                        "position",
                                        "direction",
                                        "pose",
                                        "inner_cone_angle",
                                        "outer_cone_angle",
                                        "attenuation",
                                        "name"};
    for (const auto& item : d) {
        const std::string key = py::str(item.first);
        if (std::find_if(std::begin(KNOWN), std::end(KNOWN), [&](const char* k) { return key == k; }) ==
            std::end(KNOWN))
            throw std::invalid_argument(where + ": unknown key \"" + key + "\"");
    }
    python::LightRequest request;
    scene::Light& light = request.light;
    const std::string type = d.contains("type") ? d["type"].cast<std::string>() : "point";
    if (type == "point")
        light.type = scene::Light::Type::Point;
    else if (type == "spot")
        light.type = scene::Light::Type::Spot;
    else if (type == "directional")
        light.type = scene::Light::Type::Directional;
    else
        throw std::invalid_argument(where + ".type: \"" + type + "\" is not point, spot or directional");
    if (d.contains("name")) light.name = d["name"].cast<std::string>();
    if (d.contains("color")) {
        const glm::dvec3 color = vectorFrom(d["color"], where + ".color");
        if (!(color.x >= 0 && color.y >= 0 && color.z >= 0))
            throw std::invalid_argument(where + ".color: must be >= 0");
        light.color = glm::vec3(color);
    }
    if (d.contains("intensity")) {
        const double intensity = d["intensity"].cast<double>();
        if (!(intensity >= 0.0)) throw std::invalid_argument(where + ".intensity: must be >= 0");
        light.intensity =
            static_cast<float>(std::min(intensity, static_cast<double>(std::numeric_limits<float>::max())));
    }
    if (d.contains("range") && !d["range"].is_none()) {
        const double range = d["range"].cast<double>();
        if (!(range > 0.0)) throw std::invalid_argument(where + ".range: must be > 0");
        light.range = static_cast<float>(range);
    }
    if (light.type == scene::Light::Type::Spot) {
        const double inner = d.contains("inner_cone_angle") ? d["inner_cone_angle"].cast<double>() : 0.0;
        const double outer =
            d.contains("outer_cone_angle") ? d["outer_cone_angle"].cast<double>() : std::numbers::pi / 4;
        if (!scene::validSpotCones(inner, outer))
            throw std::invalid_argument(where + ": cone angles must satisfy 0 <= inner_cone_angle < "
                                                "outer_cone_angle <= pi/2");
        light.innerConeAngle = static_cast<float>(inner);
        light.outerConeAngle = static_cast<float>(outer);
    }
    if (d.contains("attenuation")) {
        const glm::dvec3 k = vectorFrom(d["attenuation"], where + ".attenuation");
        if (!(k.x >= 0.0 && k.y >= 0.0 && k.z >= 0.0) || k.x + k.y + k.z <= 0.0)
            throw std::invalid_argument(where + ".attenuation: coefficients must be >= 0 and not all 0");
        light.classicAttenuation = glm::vec3(k);
    }
    if (d.contains("pose")) {
        if (d.contains("position") || d.contains("direction"))
            throw std::invalid_argument(where + ": give pose, or position and direction, not both");
        request.world = matrixFrom(d["pose"], where + ".pose");
        return request;
    }
    // The light points down its frame's -Z: the direction is -Z, any X and Y completing it.
    const glm::dvec3 position =
        d.contains("position") ? vectorFrom(d["position"], where + ".position") : glm::dvec3(0.0);
    glm::dvec3 direction = d.contains("direction") ? vectorFrom(d["direction"], where + ".direction")
                                                   : glm::dvec3(0.0, 0.0, -1.0);
    if (!(glm::length(direction) > 0.0)) throw std::invalid_argument(where + ".direction: must not be 0");
    const glm::dvec3 back = -glm::normalize(direction);
    const glm::dvec3 helper = std::abs(back.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 right = glm::normalize(glm::cross(helper, back));
    request.world = glm::dmat4(glm::dvec4(right, 0.0), glm::dvec4(glm::cross(back, right), 0.0),
                               glm::dvec4(back, 0.0), glm::dvec4(position, 1.0));
    return request;
}

render::Tonemap tonemapFrom(const std::string& name) {
    const auto tonemap = render::parseTonemap(name);
    if (!tonemap) throw std::invalid_argument("tonemap: \"" + name + "\" is not neutral, aces or none");
    return *tonemap;
}

render::LightCulling cullingFrom(const std::string& name) {
    const auto culling = render::parseLightCulling(name);
    if (!culling)
        throw std::invalid_argument("light_culling: \"" + name + "\" is not auto, tiled, none or volumes");
    return *culling;
}

class Scene {
  public:
    Scene(std::shared_ptr<LoadedFile> file) : file_(std::move(file)) {}
    LoadedFile& file() const { return *file_; }

  private:
    std::shared_ptr<LoadedFile> file_;
};

class Renderer {
  public:
    Renderer(int width, int height, const std::string& backend, const std::string& shaderRoot) {
        python::EngineSettings settings{width, height, gl::parseBackend(backend),
                                        std::filesystem::path(shaderRoot)};
        py::gil_scoped_release release;
        engine_ = Engine::create(settings);
    }

    Scene load(const std::filesystem::path& path, std::optional<int> sceneIndex, const std::string& variant,
               const std::string& environment, float environmentIntensity, float environmentRotation,
               const std::string& environmentBackground, int shOrder, std::optional<std::string> shWindow,
               std::uint64_t maxTriangles, std::uint64_t maxGpuBytes, std::uint64_t maxImagePixels,
               std::uint64_t maxTotalImagePixels, std::uint64_t maxBufferBytes,
               std::uint64_t maxAccessorBytes, int maxNodeDepth, float anisotropy) {
        python::LoadRequest request;
        request.file = path;
        request.sceneIndex = sceneIndex;
        request.variant = variant;
        request.environment = environment;
        render::EnvironmentSettings& env = request.environmentSettings;
        env.intensity = environmentIntensity;
        env.rotationDegrees = environmentRotation;
        const auto background = render::parseEnvironmentBackground(environmentBackground);
        if (!background)
            throw std::invalid_argument("env_background: \"" + environmentBackground +
                                        "\" is not blur, sharp or none");
        env.background = *background;
        if (shOrder < 0 || shOrder > 8) throw std::invalid_argument("sh_order: 0 to 8");
        env.shOrder = shOrder;
        if (shWindow) {
            try {
                env.window = shading::parseShWindow(*shWindow);
            } catch (const std::invalid_argument&) {
                throw std::invalid_argument("sh_window: \"" + *shWindow + "\" is not none, hann or lanczos");
            }
        }
        request.maxTriangles = maxTriangles;
        request.maxGpuBytes = maxGpuBytes;
        request.limits.maxImagePixels = maxImagePixels;
        request.limits.maxTotalImagePixels = maxTotalImagePixels;
        request.limits.maxBufferBytes = maxBufferBytes;
        request.limits.maxAccessorBytes = maxAccessorBytes;
        if (maxNodeDepth < 1) throw std::invalid_argument("max_node_depth: at least 1");
        request.limits.maxNodeDepth = maxNodeDepth;
        if (!(anisotropy >= 1.0f)) throw std::invalid_argument("anisotropy must be >= 1");
        request.anisotropy = anisotropy;
        std::shared_ptr<LoadedFile> file;
        {
            py::gil_scoped_release release;
            file = engine_->load(request);
        }
        if (!file->warnings.empty()) {
            const py::object warn = py::module_::import("warnings").attr("warn");
            for (const std::string& warning : file->warnings)
                warn(path.string() + ": " + warning, py::module_::import("builtins").attr("UserWarning"), 3);
        }
        return Scene(std::move(file));
    }

    py::dict render(const Scene& scene, py::object camera, py::object pose, py::object poses, double yfov,
                    py::object intrinsics, py::object cvPose, py::object cvPoses, std::optional<float> znear,
                    std::optional<float> zfar, const std::vector<std::string>& outputs, py::object lights,
                    bool sceneLights, bool defaultLight, float exposure, const std::string& tonemap,
                    const std::string& lightCulling, bool forward, std::optional<double> time,
                    const std::string& animation, bool specularAa, int samples) {
        std::vector<python::ViewRequest> views;
        bool batch = false;
        python::ViewRequest base;
        base.yfov = yfov;
        base.znear = znear;
        base.zfar = zfar;
        if (!intrinsics.is_none())
            base.intrinsics = intrinsicsFrom(intrinsics, engine_->width(), engine_->height());
        if (!camera.is_none()) base.cameraIndex = camera.cast<int>();
        const int poseKinds = (pose.is_none() ? 0 : 1) + (poses.is_none() ? 0 : 1) +
                              (cvPose.is_none() ? 0 : 1) + (cvPoses.is_none() ? 0 : 1);
        if (poseKinds > 1) throw std::invalid_argument("give one of pose, poses, cv_pose or cv_poses");
        if (!pose.is_none()) base.pose = matrixFrom(pose, "pose");
        if (!cvPose.is_none()) base.worldToCameraCv = matrixFrom(cvPose, "cv_pose");
        if (!poses.is_none() || !cvPoses.is_none()) {
            batch = true;
            const bool cv = !cvPoses.is_none();
            for (const glm::dmat4& m : matricesFrom(cv ? cvPoses : poses, cv ? "cv_poses" : "poses")) {
                python::ViewRequest view = base;
                (cv ? view.worldToCameraCv : view.pose) = m;
                views.push_back(view);
            }
        } else {
            views.push_back(base);
        }
        python::FrameRequest request;
        request.outputs = outputs;
        if (!lights.is_none()) {
            std::size_t index = 0;
            for (const py::handle light : lights) request.lights.push_back(lightFrom(light, index++));
        }
        request.sceneLights = sceneLights;
        request.defaultLight = defaultLight;
        request.exposureEv = exposure;
        request.tonemap = tonemapFrom(tonemap);
        request.lightCulling = cullingFrom(lightCulling);
        request.path = forward ? render::RenderPath::Forward : render::RenderPath::Deferred;
        request.time = time;
        request.animation = animation;
        request.specularAa = specularAa;
        if (samples < 1 || samples > app::MAX_SHOT_SAMPLES)
            throw std::invalid_argument("samples: expected 1 to " + std::to_string(app::MAX_SHOT_SAMPLES) +
                                        ", got " + std::to_string(samples));
        request.samples = samples;

        std::vector<python::OutputArray> arrays;
        {
            py::gil_scoped_release release;
            arrays = engine_->render(scene.file(), views, request);
        }
        py::dict result;
        for (python::OutputArray& array : arrays) {
            std::vector<py::ssize_t> shape;
            if (batch) shape.push_back(array.views);
            shape.push_back(array.height);
            shape.push_back(array.width);
            if (array.kind.channels > 1) shape.push_back(array.kind.channels);
            switch (array.kind.type) {
            case python::ElementType::UInt8:
                result[py::str(array.kind.name)] = arrayOwning(std::move(array.u8), shape);
                break;
            case python::ElementType::Float32:
                result[py::str(array.kind.name)] = arrayOwning(std::move(array.f32), shape);
                break;
            case python::ElementType::Int32:
                result[py::str(array.kind.name)] = arrayOwning(std::move(array.i32), shape);
                break;
            }
        }
        return result;
    }

    py::list lastFrameStats() const {
        py::list frames;
        for (const render::FrameStats& stats : engine_->lastStats()) {
            py::dict frame;
            frame["frame_ms"] = stats.frameMs;
            frame["path"] = stats.path;
            frame["light_culling"] = stats.lightCulling;
            frame["draw_calls"] = stats.drawCalls;
            frame["triangles"] = stats.triangles;
            py::dict passes;
            for (const auto& pass : stats.passes) passes[py::str(pass.name)] = pass.gpuMs;
            frame["passes_gpu_ms"] = passes;
            frames.append(frame);
        }
        return frames;
    }

    const Engine& engine() const { return *engine_; }

  private:
    std::shared_ptr<Engine> engine_;
};

} // namespace

PYBIND11_MODULE(_nacre, m) {
    m.doc() = "Nacre's renderer: glTF 2.0 scenes rendered headless into numpy arrays (docs/python.md)";
    // nacre-shot's exit 2 (bad input) is ValueError; no GL context is RuntimeError.
    py::register_exception_translator([](std::exception_ptr pointer) {
        try {
            if (pointer) std::rethrow_exception(pointer);
        } catch (const scene::LoadError& error) {
            PyErr_SetString(PyExc_ValueError, error.what());
        } catch (const environment::EnvironmentError& error) {
            PyErr_SetString(PyExc_ValueError, error.what());
        } catch (const std::out_of_range& error) { // a scene, camera or animation the file lacks
            PyErr_SetString(PyExc_ValueError, error.what());
        } catch (const std::invalid_argument& error) {
            PyErr_SetString(PyExc_ValueError, error.what());
        } catch (const gl::ContextError& error) {
            PyErr_SetString(PyExc_RuntimeError, error.what());
        }
    });

    py::class_<Scene>(m, "Scene", "A loaded glTF file, on the GPU until the object is freed")
        .def_property_readonly("file", [](const Scene& s) { return s.file().file; })
        .def_property_readonly("warnings", [](const Scene& s) { return s.file().warnings; })
        .def_property_readonly("camera_count",
                               [](const Scene& s) { return s.file().loaded.flat.cameras.size(); })
        .def_property_readonly("light_count",
                               [](const Scene& s) { return s.file().loaded.flat.lights.size(); })
        .def_property_readonly("node_count",
                               [](const Scene& s) { return s.file().loaded.scene.nodes.size(); })
        .def_property_readonly("material_count",
                               [](const Scene& s) { return s.file().loaded.scene.materials.size(); })
        .def_property_readonly("animations",
                               [](const Scene& s) {
                                   std::vector<std::string> names;
                                   for (const auto& a : s.file().loaded.scene.animations)
                                       names.push_back(a.name);
                                   return names;
                               })
        .def_property_readonly("bounds", [](const Scene& s) {
            const auto& rest = s.file().rest;
            return py::make_tuple(std::vector<double>{rest.boundsMin.x, rest.boundsMin.y, rest.boundsMin.z},
                                  std::vector<double>{rest.boundsMax.x, rest.boundsMax.y, rest.boundsMax.z});
        });

    py::class_<Renderer>(m, "Renderer", "One headless GL context, kept for the object's lifetime")
        // Strings, not paths, for the optional files: pybind11 gives an empty std::filesystem::path to
        // Python as Path("."), which would come back as the current folder.
        .def(py::init<int, int, const std::string&, const std::string&>(), py::arg("width") = 640,
             py::arg("height") = 480, py::arg("backend") = "auto", py::arg("shader_root") = "")
        .def("load", &Renderer::load, py::arg("path"), py::arg("scene") = py::none(), py::arg("variant") = "",
             py::arg("env") = "", py::arg("env_intensity") = 1.0f, py::arg("env_rotation") = 0.0f,
             py::arg("env_background") = "blur", py::arg("sh_order") = 2, py::arg("sh_window") = py::none(),
             py::arg("max_triangles") = geometry::kDefaultMaxTriangles,
             py::arg("max_gpu_bytes") = std::uint64_t{3} << 28,
             py::arg("max_image_pixels") = scene::LoadLimits{}.maxImagePixels,
             py::arg("max_total_image_pixels") = scene::LoadLimits{}.maxTotalImagePixels,
             py::arg("max_buffer_bytes") = scene::LoadLimits{}.maxBufferBytes,
             py::arg("max_accessor_bytes") = scene::LoadLimits{}.maxAccessorBytes,
             py::arg("max_node_depth") = scene::LoadLimits{}.maxNodeDepth, py::arg("anisotropy") = 1.0f)
        .def("render", &Renderer::render, py::arg("scene"), py::kw_only(), py::arg("camera") = py::none(),
             py::arg("pose") = py::none(), py::arg("poses") = py::none(), py::arg("yfov") = 0.8,
             py::arg("intrinsics") = py::none(), py::arg("cv_pose") = py::none(),
             py::arg("cv_poses") = py::none(), py::arg("znear") = py::none(), py::arg("zfar") = py::none(),
             py::arg("outputs") = std::vector<std::string>{"color"}, py::arg("lights") = py::none(),
             py::arg("scene_lights") = true, py::arg("default_light") = true, py::arg("exposure") = 0.0f,
             py::arg("tonemap") = "neutral", py::arg("light_culling") = "auto", py::arg("forward") = false,
             py::arg("time") = py::none(), py::arg("animation") = "all", py::arg("specular_aa") = false,
             py::arg("samples") = 1)
        .def("last_frame_stats", &Renderer::lastFrameStats,
             "The last render call's frames (the last view's): time, path, passes' GPU times")
        .def_property_readonly(
            "last_render_ms", [](const Renderer& r) { return r.engine().lastRenderMs(); },
            "The last render call's time in C++, without the Python binding")
        .def_property_readonly("width", [](const Renderer& r) { return r.engine().width(); })
        .def_property_readonly("height", [](const Renderer& r) { return r.engine().height(); })
        .def_property_readonly("backend", [](const Renderer& r) { return r.engine().backend(); })
        .def_property_readonly("gl_renderer", [](const Renderer& r) { return r.engine().glRenderer(); });

    m.def("output_names", &python::outputNames, "Every name Renderer.render's outputs may hold");
}
