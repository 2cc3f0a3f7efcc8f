// Binding helpers for modules, ports and message payloads (include from bind_<component>.cpp).
//
// USAGE (bindFramework runs first, so SysModel and every payload already in messages.h are
// registered before your bind function runs):
//
//   #include "bind_framework.h"
//   void bindStepper(py::module_& m) {
//     // A module: class_<StepperMotor, SysModel>; a py::init<>() is added when the module is
//     // default constructible. ModelTag, moduleID, Reset, UpdateState come from SysModel.
//     auto cls = bindModule<StepperMotor>(m, "StepperMotor", "doc");
//     bindInMsg(cls, "motorStepCommandInMsg", &StepperMotor::motorStepCommandInMsg);
//     bindOutMsg(cls, "stepperMotorOutMsg", &StepperMotor::stepperMotorOutMsg);
//     cls.def_property(...);  // config as usual
//   }
//
// A payload you append to messages.h: bind it once, in your bind function, listing every field
// (the list is the field table the recorder extracts numpy columns from):
//
//   bindPayload<FooMsgPayload>(m, "Foo", "doc")
//       .field("theta", &FooMsgPayload::theta, "[rad] ...")    // scalar: float/int attribute
//       .field("r_PM_M", &FooMsgPayload::r_PM_M, "[m] ...");   // double[3]: numpy view (3,)
//
// gives Python classes FooMsgPayload (fields as attributes, kwargs constructor, NaN-free
// write), FooMsg (Message<T>: write(payload, time=0, moduleID=0) returning the message, read(),
// header(), isWritten(), isLinked(), timeWritten(), recorder(timeDiff=0, onChange=False),
// addSubscriber()), FooMsgReader (ReadFunctor<T>: subscribeTo(msg), __call__(), isLinked(),
// isWritten(), timeWritten(), header(), requireLinked(), recorder(...)) and FooMsgRecorder
// (Recorder<T>, a SysModel: times(), timesWritten(), size(), clear(), sample(i), and one
// read-only numpy property per numeric field: shape (N,) for scalars, (N, 3) for double[3]).
// A field that is an array of structs (e.g. segments[kMaxProfileSegments]) needs its element
// struct bound first with bindStruct<Elem>(m, "ElemName").field(...); such a field is a list
// of element references on the payload and has no recorder column (use rec.sample(i)).
//
// Lifetimes: a port returned by bindInMsg/bindOutMsg keeps its module alive; subscribeTo keeps
// the message alive as long as the reading module (or stand-alone reader); a recorder keeps
// its message alive; sim.AddModelToTask keeps the model alive while the simulation lives.
// Modules, messages and readers show these references to Python's cycle collector
// (detail::collectKeptAlive), so modules reading each other's messages are freed together.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "framework/message.h"
#include "framework/recorder.h"
#include "framework/sys_model.h"

namespace gimbalkit::python {

namespace py = pybind11;

// ---- modules and ports ----------------------------------------------------------------------

//! py::class_<Module, SysModel> named `name`, with a default constructor when there is one.
template <class Module, class... Options>
py::class_<Module, SysModel, Options...> bindModule(py::module_& m, const char* name,
                                                    const char* doc = "") {
  static_assert(std::is_base_of_v<SysModel, Module>, "bindModule needs a SysModel subclass");
  py::class_<Module, SysModel, Options...> cls(m, name, doc);
  if constexpr (std::is_default_constructible_v<Module>) {
    cls.def(py::init<>());
  }
  return cls;
}

//! Read-only property `name` returning the module's output message (keeps the module alive).
template <class Cls, class Owner, class T>
void bindOutMsg(Cls& cls, const char* name, Message<T> Owner::* member, const char* doc = "") {
  using Module = typename Cls::type;
  cls.def_property_readonly(
      name, [member](Module& self) -> Message<T>& { return self.*member; },
      py::return_value_policy::reference_internal, doc);
}

//! Read-only property `name` returning the module's input port (keeps the module alive).
template <class Cls, class Owner, class T>
void bindInMsg(Cls& cls, const char* name, ReadFunctor<T> Owner::* member, const char* doc = "") {
  using Module = typename Cls::type;
  cls.def_property_readonly(
      name, [member](Module& self) -> ReadFunctor<T>& { return self.*member; },
      py::return_value_policy::reference_internal, doc);
}

// ---- payload field tables -------------------------------------------------------------------

namespace detail {

//! Python type name of `v`, for messages ("str", "NoneType", "numpy.ndarray").
inline std::string typeName(py::handle v) {
  const py::handle t = py::type::handle_of(v);
  const std::string mod = py::str(t.attr("__module__"));
  const std::string name = py::str(t.attr("__qualname__"));
  return mod == "builtins" ? name : mod + "." + name;
}

//! What the bindings know about a bound struct: its fields, how to set one from Python, and a
//! NaN check (throws std::invalid_argument naming the field) used when Python writes a message.
template <class S>
struct StructInfo {
  std::string className{};
  std::vector<std::string> fieldNames{};
  std::map<std::string, std::function<void(S&, py::handle)>> setters{};
  std::vector<std::function<void(const S&, const std::string&)>> nanChecks{};
  std::vector<std::function<std::string(const S&)>> reprs{};

  void checkNoNan(const S& s, const std::string& where) const {
    for (const auto& check : nanChecks) check(s, where);
  }
};

//! One StructInfo per bound type, shared by every binding file of the extension.
template <class S>
std::shared_ptr<StructInfo<S>>& structInfo() {
  static std::shared_ptr<StructInfo<S>> info{};
  return info;
}

template <class A>
auto* firstElement(A& a) {
  if constexpr (std::is_array_v<A>) {
    return firstElement(a[0]);
  } else {
    return &a;
  }
}

template <class A>
std::vector<py::ssize_t> arrayShape() {
  std::vector<py::ssize_t> shape{};
  if constexpr (std::rank_v<A> >= 1) shape.push_back(static_cast<py::ssize_t>(std::extent_v<A, 0>));
  if constexpr (std::rank_v<A> >= 2) shape.push_back(static_cast<py::ssize_t>(std::extent_v<A, 1>));
  if constexpr (std::rank_v<A> >= 3) shape.push_back(static_cast<py::ssize_t>(std::extent_v<A, 2>));
  static_assert(std::rank_v<A> <= 3, "payload arrays of rank > 3 are not supported");
  return shape;
}

inline std::string shapeText(const std::vector<py::ssize_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    s += (i ? ", " : "") + std::to_string(shape[i]);
  }
  return s + (shape.size() == 1 ? ",)" : ")");
}

//! Copies a Python array-like into a numeric C array field, checking size and kind.
template <class A>
void assignNumericArray(A& dst, py::handle src, const std::string& where) {
  using E = std::remove_all_extents_t<A>;
  constexpr std::size_t kCount = sizeof(A) / sizeof(E);
  py::array arr = py::array::ensure(src);
  if (!arr) {
    throw py::type_error(where + ": expected a sequence of " + std::to_string(kCount) + " numbers");
  }
  const char kind = arr.dtype().kind();
  const bool numeric = kind == 'f' || kind == 'i' || kind == 'u' || kind == 'b';
  if (!numeric || (std::is_integral_v<E> && kind == 'f')) {
    throw py::type_error(where + ": array of dtype kind '" + std::string(1, kind) +
                         "' given; expected " + (std::is_integral_v<E> ? "integers" : "numbers"));
  }
  if (static_cast<std::size_t>(arr.size()) != kCount) {
    throw std::invalid_argument(where + ": " + std::to_string(arr.size()) +
                                " values given, expected " + std::to_string(kCount) + " " +
                                shapeText(arrayShape<A>()));
  }
  auto typed = py::array_t<E, py::array::c_style | py::array::forcecast>::ensure(arr);
  const E* p = typed.data();
  E* out = firstElement(dst);
  for (std::size_t k = 0; k < kCount; ++k) out[k] = p[k];
}

}  // namespace detail

//! Binds a plain struct as a Python class with one attribute per listed field.
template <class S>
class StructBinder {
 public:
  StructBinder(py::module_& m, const std::string& className, const char* doc = "")
      : cls_(m, className.c_str(), doc), info_(std::make_shared<detail::StructInfo<S>>()) {
    if (detail::structInfo<S>()) {
      throw std::logic_error("bindings: " + className + " is bound twice");
    }
    info_->className = className;
    detail::structInfo<S>() = info_;
    auto info = info_;
    cls_.def(
        py::init([info](const py::kwargs& kwargs) {
          S s{};
          for (const auto& item : kwargs) {
            const std::string key = py::str(item.first);
            auto it = info->setters.find(key);
            if (it == info->setters.end()) {
              throw py::type_error(info->className + "() got an unexpected keyword '" + key + "'");
            }
            it->second(s, item.second);
          }
          return s;
        }),
        "Default payload, then any field=value keywords.");
    cls_.def(py::init([](const S& other) { return S(other); }), py::arg("other"), "Copy.");
    cls_.def("__repr__", [info](const S& s) {
      std::string out = info->className + "(";
      for (std::size_t i = 0; i < info->reprs.size(); ++i) {
        out += (i ? ", " : "") + info->fieldNames[i] + "=" + info->reprs[i](s);
      }
      return out + ")";
    });
  }

  //! Adds attribute `name` for `member` (scalar, numeric array, struct, or array of structs).
  template <class F>
  StructBinder& field(const char* name, F S::* member, const char* doc = "") {
    const std::string key = name;
    const std::string where = info_->className + "." + key;
    info_->fieldNames.push_back(key);
    if constexpr (std::is_arithmetic_v<F>) {
      cls_.def_property(
          name, [member](const S& s) { return s.*member; }, [member](S& s, F v) { s.*member = v; },
          doc);
      info_->setters[key] = [member, where](S& s, py::handle v) {
        try {
          s.*member = v.cast<F>();
        } catch (const py::cast_error&) {
          throw py::type_error(where + ": expected " +
                               (std::is_same_v<F, bool> ? "a bool"
                                : std::is_integral_v<F> ? "an integer"
                                                        : "a number") +
                               ", got " + detail::typeName(v));
        }
      };
      if constexpr (std::is_floating_point_v<F>) {
        info_->nanChecks.push_back([member, key](const S& s, const std::string& w) {
          if (std::isnan(s.*member)) {
            throw std::invalid_argument(w + "." + key + " is NaN");
          }
        });
      }
      info_->reprs.push_back(
          [member](const S& s) { return std::string(py::repr(py::cast(s.*member))); });
    } else if constexpr (std::is_array_v<F> && std::is_arithmetic_v<std::remove_all_extents_t<F>>) {
      using E = std::remove_all_extents_t<F>;
      cls_.def_property(
          name,
          [member](py::object self) {
            S& s = self.cast<S&>();
            return py::array_t<E>(detail::arrayShape<F>(), detail::firstElement(s.*member), self);
          },
          [member, where](S& s, py::handle v) { detail::assignNumericArray(s.*member, v, where); },
          doc);
      info_->setters[key] = [member, where](S& s, py::handle v) {
        detail::assignNumericArray(s.*member, v, where);
      };
      if constexpr (std::is_floating_point_v<E>) {
        info_->nanChecks.push_back([member, key](const S& s, const std::string& w) {
          const E* p = detail::firstElement(s.*member);
          for (std::size_t k = 0; k < sizeof(F) / sizeof(E); ++k) {
            if (std::isnan(p[k])) {
              throw std::invalid_argument(w + "." + key + "[" + std::to_string(k) + "] is NaN");
            }
          }
        });
      }
      info_->reprs.push_back([member](const S& s) {
        const E* p = detail::firstElement(s.*member);
        std::string out = "[";
        for (std::size_t k = 0; k < sizeof(F) / sizeof(E); ++k) {
          out += (k ? ", " : "") + std::string(py::repr(py::cast(p[k])));
        }
        return out + "]";
      });
    } else if constexpr (std::is_array_v<F> && std::rank_v<F> == 1 &&
                         std::is_class_v<std::remove_extent_t<F>>) {
      using E = std::remove_extent_t<F>;
      constexpr std::size_t kCount = std::extent_v<F>;
      auto elemInfo = detail::structInfo<E>();
      if (!elemInfo) {
        throw std::logic_error("bindings: bind the element struct of " + where +
                               " with bindStruct first");
      }
      auto assign = [member, where, elemInfo](S& s, py::handle v) {
        if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v) ||
            py::isinstance<py::bytes>(v)) {
          throw py::type_error(where + ": expected a list of at most " + std::to_string(kCount) +
                               " " + elemInfo->className + ", got " + detail::typeName(v));
        }
        py::sequence seq = py::reinterpret_borrow<py::sequence>(v);
        if (static_cast<std::size_t>(py::len(seq)) > kCount) {
          throw std::invalid_argument(where + ": expected a sequence of at most " +
                                      std::to_string(kCount) + " elements, got " +
                                      std::to_string(py::len(seq)));
        }
        F tmp{};
        for (std::size_t k = 0; k < static_cast<std::size_t>(py::len(seq)); ++k) {
          const py::object item = seq[k];
          if (!py::isinstance<E>(item)) {
            throw py::type_error(where + "[" + std::to_string(k) + "]: expected a " +
                                 elemInfo->className + ", got " + detail::typeName(item));
          }
          tmp[k] = item.template cast<const E&>();
        }
        for (std::size_t k = 0; k < kCount; ++k) (s.*member)[k] = tmp[k];
      };
      cls_.def_property(
          name,
          [member](py::object self) {
            S& s = self.cast<S&>();
            py::list out{};
            for (std::size_t k = 0; k < kCount; ++k) {
              out.append(
                  py::cast(&(s.*member)[k], py::return_value_policy::reference_internal, self));
            }
            return out;
          },
          assign,
          (std::string(doc) + " (list of " + std::to_string(kCount) +
           " element references; assign a list of at most that many, the rest are reset)")
              .c_str());
      info_->setters[key] = assign;
      info_->nanChecks.push_back([member, key, elemInfo](const S& s, const std::string& w) {
        for (std::size_t k = 0; k < kCount; ++k) {
          elemInfo->checkNoNan((s.*member)[k], w + "." + key + "[" + std::to_string(k) + "]");
        }
      });
      info_->reprs.push_back([elemInfo](const S&) {
        return "[" + std::to_string(kCount) + " x " + elemInfo->className + "]";
      });
    } else if constexpr (std::is_class_v<F>) {
      auto elemInfo = detail::structInfo<F>();
      if (!elemInfo) {
        throw std::logic_error("bindings: bind the struct type of " + where +
                               " with bindStruct first");
      }
      cls_.def_property(
          name, [member](S& s) -> F& { return s.*member; },
          [member](S& s, const F& v) { s.*member = v; },
          py::return_value_policy::reference_internal, doc);
      info_->setters[key] = [member, where, elemInfo](S& s, py::handle v) {
        if (!py::isinstance<F>(v)) {
          throw py::type_error(where + ": expected a " + elemInfo->className + ", got " +
                               detail::typeName(v));
        }
        s.*member = v.cast<const F&>();
      };
      info_->nanChecks.push_back([member, key, elemInfo](const S& s, const std::string& w) {
        elemInfo->checkNoNan(s.*member, w + "." + key);
      });
      info_->reprs.push_back(
          [member](const S& s) { return std::string(py::repr(py::cast(s.*member))); });
    } else {
      static_assert(std::is_arithmetic_v<F>, "unsupported payload field type");
    }
    return *this;
  }

  py::class_<S>& cls() { return cls_; }
  const std::shared_ptr<detail::StructInfo<S>>& info() const { return info_; }

 private:
  py::class_<S> cls_;
  std::shared_ptr<detail::StructInfo<S>> info_;
};

//! Binds struct S as Python class `className` (for element types nested in payloads).
template <class S>
StructBinder<S> bindStruct(py::module_& m, const std::string& className, const char* doc = "") {
  return StructBinder<S>(m, className, doc);
}

namespace detail {

inline bool hasAttr(const py::handle& cls, const char* name) { return py::hasattr(cls, name); }

//! tp_traverse and tp_clear over an instance's keep-alive references (pybind11's "patients":
//! keep_alive, reference_internal, keepAliveWhileReaderLives), so that the cycle collector sees
//! them: a controller reading a motor's message while the motor reads the controller's keeps
//! both alive in a cycle, which is freed once neither is reachable.
inline int traverseKeptAlive(PyObject* self, visitproc visit, void* arg) {
  Py_VISIT(Py_TYPE(self));
  if (!reinterpret_cast<py::detail::instance*>(self)->has_patients) return 0;
  int ret = 0;
  py::detail::with_internals([&](py::detail::internals& internals) {
    const auto it = internals.patients.find(self);
    if (it == internals.patients.end()) return;
    for (PyObject* patient : it->second) {
      ret = visit(patient, arg);
      if (ret != 0) return;
    }
  });
  return ret;
}

inline int clearKeptAlive(PyObject* self) {
  if (reinterpret_cast<py::detail::instance*>(self)->has_patients) {
    py::detail::clear_patients(self);
  }
  return 0;
}

//! py::custom_type_setup for SysModel (its subclasses inherit it), Message and reader classes.
inline void collectKeptAlive(PyHeapTypeObject* heapType) {
  PyTypeObject* type = &heapType->ht_type;
  type->tp_flags |= Py_TPFLAGS_HAVE_GC;
  type->tp_traverse = traverseKeptAlive;
  type->tp_clear = clearKeptAlive;
}

//! Keeps msg alive while the reader lives and, when the reader belongs to a module, while that
//! module's Python object lives (a module's port object is only a short-lived view). Cycles of
//! such references are collected (collectKeptAlive).
inline void keepAliveWhileReaderLives(py::handle reader, const SysModel* owner, py::handle msg) {
  py::detail::keep_alive_impl(reader, msg);
  if (owner != nullptr) {
    py::object ownerObj = py::cast(owner, py::return_value_policy::reference);
    py::detail::keep_alive_impl(ownerObj, msg);
  }
}

template <class T>
Recorder<T>* makeRecorder(Message<T>* msg, uint64_t timeDiff, bool onChange,
                          const std::string& tag) {
  auto* rec =
      new Recorder<T>(msg, timeDiff, onChange ? RecordMode::kOnChange : RecordMode::kInterval);
  rec->ModelTag = tag;
  return rec;
}

//! `owned` as a Python object owning it, keeping `patient` alive while it lives. This is
//! py::keep_alive<0, N> done by hand: pybind11 3.1.0 runs a keep_alive<0, N> post-call hook
//! even for an overload whose arguments failed to convert, and dereferences the "try the next
//! overload" marker (a segfault on any wrong-type argument; upstream pull request 6154).
// A Python object known to hold a T: signatures and stubs show T, not object.
template <class T>
struct TypedObject : py::object {
  using py::object::object;
  explicit TypedObject(py::object o) : py::object(std::move(o)) {}
  static bool check_(py::handle h) { return py::isinstance<T>(h); }
};

template <class P>
TypedObject<P> keepingAlive(P* owned, py::handle patient) {
  py::object ret = py::cast(owned, py::return_value_policy::take_ownership);
  py::detail::keep_alive_impl(ret, patient);
  return TypedObject<P>(std::move(ret));
}

}  // namespace detail

//! Binds payload T as <name>MsgPayload with the Message, reader and recorder classes.
template <class T>
class PayloadBinder {
 public:
  PayloadBinder(py::module_& m, const std::string& name, const char* doc)
      : payload_(m, name + "MsgPayload", doc),
        msg_(m, (name + "Msg").c_str(), ("Message carrying a " + name + "MsgPayload.").c_str(),
             py::custom_type_setup(detail::collectKeptAlive)),
        reader_(m, (name + "MsgReader").c_str(), ("Input port reading a " + name + "Msg.").c_str(),
                py::custom_type_setup(detail::collectKeptAlive)),
        recorder_(m, (name + "MsgRecorder").c_str(),
                  ("Recorder of a " + name + "Msg (a SysModel: add it to a task).").c_str()) {
    auto info = payload_.info();
    const std::string msgName = name + "Msg";
    const std::string recName = name + "MsgRecorder";
    using Msg = Message<T>;
    using Reader = ReadFunctor<T>;
    using Rec = Recorder<T>;

    msg_.def(py::init<>())
        .def(
            "write",
            [info, msgName](Msg& msg, const T& payload, uint64_t time, int64_t moduleID) -> Msg& {
              info->checkNoNan(payload, msgName + ".write: payload");
              msg.write(payload, moduleID, time);
              return msg;
            },
            py::arg("payload"), py::arg("time") = 0, py::arg("moduleID") = 0,
            py::return_value_policy::reference,
            "Store a copy of payload as written at `time` [ns]; returns this message.")
        .def(
            "read", [](const Msg& msg) { return msg.read(); }, "Copy of the payload.")
        .def("header", [](const Msg& msg) { return msg.header(); })
        .def("isWritten", &Msg::isWritten)
        .def("isLinked", &Msg::isLinked)
        .def("timeWritten", &Msg::timeWritten, "[ns] time of the last write.")
        .def(
            "recorder",
            [recName](detail::TypedObject<Msg> self, uint64_t timeDiff, bool onChange) {
              Msg& msg = self.template cast<Msg&>();
              return detail::keepingAlive(detail::makeRecorder(&msg, timeDiff, onChange, recName),
                                          self);
            },
            py::arg("timeDiff") = 0, py::arg("onChange") = false,
            "New recorder of this message: every tick at or after each multiple of timeDiff "
            "[ns] (0: every tick), or on each change of timeWritten when onChange.")
        .def(
            "addSubscriber",
            [](detail::TypedObject<Msg> self) {
              auto reader = std::make_unique<Reader>(nullptr, "reader");
              reader->subscribeTo(&self.template cast<Msg&>());
              return detail::keepingAlive(reader.release(), self);
            },
            "New stand-alone reader subscribed to this message.")
        .def("__repr__", [msgName](const Msg& msg) {
          return "<" + msgName +
                 (msg.isWritten() ? " written at " + std::to_string(msg.timeWritten()) + " ns>"
                                  : " never written>");
        });

    reader_
        .def(py::init([](const SysModel* owner, const std::string& portName) {
               return std::make_unique<Reader>(owner, portName);
             }),
             py::arg("owner") = nullptr, py::arg("portName") = "reader",
             "Stand-alone input port; owner and portName name it in errors.")
        .def(
            "subscribeTo",
            [](py::object self, Msg& msg) {
              Reader& r = self.cast<Reader&>();
              r.subscribeTo(&msg);
              detail::keepAliveWhileReaderLives(self, r.owner(),
                                                py::cast(&msg, py::return_value_policy::reference));
            },
            py::arg("msg"),
            "Read `msg` from now on (keeps it alive while the reader's module lives).")
        .def("unsubscribe", &Reader::unsubscribe)
        .def("isLinked", &Reader::isLinked)
        .def("isWritten", &Reader::isWritten)
        .def("timeWritten", &Reader::timeWritten, "[ns] timeWritten of the linked message.")
        .def("header", [](const Reader& r) { return r.header(); })
        .def("requireLinked", &Reader::requireLinked)
        .def_property_readonly("portName", &Reader::portName)
        .def(
            "__call__", [](const Reader& r) { return r(); }, "Copy of the linked payload.")
        .def(
            "recorder",
            [recName](detail::TypedObject<Reader> self, uint64_t timeDiff, bool onChange) {
              Reader& r = self.template cast<Reader&>();
              r.requireLinked();
              return detail::keepingAlive(
                  detail::makeRecorder(r.linkedMessage(), timeDiff, onChange, recName), self);
            },
            py::arg("timeDiff") = 0, py::arg("onChange") = false,
            "New recorder of the message this input is linked to now.");

    recorder_
        .def(py::init([recName](Msg& msg, uint64_t timeDiff, bool onChange) {
               return detail::makeRecorder(&msg, timeDiff, onChange, recName);
             }),
             py::arg("msg"), py::arg("timeDiff") = 0, py::arg("onChange") = false,
             py::keep_alive<1, 2>(), "Same as msg.recorder(timeDiff, onChange).")
        .def(
            "times",
            [](const Rec& rec) {
              py::array_t<uint64_t> out(static_cast<py::ssize_t>(rec.size()));
              uint64_t* p = out.mutable_data();
              rec.samples().forEach([&p](const RecordedSample<T>& s) { *p++ = s.time; });
              return out;
            },
            "[ns] tick time of each sample (uint64 array).")
        .def(
            "timesWritten",
            [](const Rec& rec) {
              py::array_t<uint64_t> out(static_cast<py::ssize_t>(rec.size()));
              uint64_t* p = out.mutable_data();
              rec.samples().forEach([&p](const RecordedSample<T>& s) { *p++ = s.timeWritten; });
              return out;
            },
            "[ns] the message's timeWritten at each sample (uint64 array).")
        .def("size", &Rec::size)
        .def("__len__", &Rec::size)
        .def_property_readonly("sampleBytes", &Rec::sampleBytes,
                               "[bytes] memory of one sample (payload, time, timeWritten).")
        .def("clear", &Rec::clear, "Drop every sample.")
        .def(
            "sample",
            [](const Rec& rec, py::ssize_t i) {
              const auto n = static_cast<py::ssize_t>(rec.size());
              if (i < -n || i >= n) {
                throw py::index_error(rec.displayName() + ": sample index " + std::to_string(i) +
                                      " out of range for " + std::to_string(n) + " samples");
              }
              return rec.sample(static_cast<std::size_t>(i < 0 ? i + n : i)).payload;
            },
            py::arg("i"), "Copy of the payload of sample i (negative counts from the end).")
        .def("updateTimeInterval", &Rec::updateTimeInterval, py::arg("timeDiff"))
        .def_property_readonly("timeInterval", &Rec::intervalNanos, "[ns] recording interval.")
        .def_property_readonly("onChange",
                               [](const Rec& rec) { return rec.mode() == RecordMode::kOnChange; })
        .def_property_readonly(
            "inMsg", [](Rec& rec) -> Reader& { return rec.inMsg; },
            py::return_value_policy::reference_internal);
    recorder_.attr("_fields") = py::tuple();
  }

  //! Adds a payload field; numeric fields also get a recorder column of the same name.
  template <class F>
  PayloadBinder& field(const char* name, F T::* member, const char* doc = "") {
    payload_.field(name, member, doc);
    using E = std::remove_all_extents_t<F>;
    if constexpr (std::is_arithmetic_v<E>) {
      if (detail::hasAttr(recorder_, name)) {
        throw std::logic_error(std::string("bindings: payload field '") + name +
                               "' clashes with a recorder method");
      }
      recorder_.def_property_readonly(
          name,
          [member](const Recorder<T>& rec) {
            std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(rec.size())};
            if constexpr (std::is_array_v<F>) {
              for (auto d : detail::arrayShape<F>()) shape.push_back(d);
            }
            py::array_t<E> out(shape);
            E* p = out.mutable_data();
            constexpr std::size_t kCount = sizeof(F) / sizeof(E);
            rec.samples().forEach([&p, member](const RecordedSample<T>& s) {
              const E* src = detail::firstElement(s.payload.*member);
              for (std::size_t k = 0; k < kCount; ++k) *p++ = src[k];
            });
            return out;
          },
          (std::string(doc) + " (one row per sample)").c_str());
      py::tuple old = recorder_.attr("_fields");
      py::list names(old);
      names.append(name);
      recorder_.attr("_fields") = py::tuple(names);
    }
    return *this;
  }

  py::class_<T>& payloadClass() { return payload_.cls(); }
  py::class_<Message<T>>& msgClass() { return msg_; }
  py::class_<ReadFunctor<T>>& readerClass() { return reader_; }
  py::class_<Recorder<T>, SysModel>& recorderClass() { return recorder_; }

 private:
  StructBinder<T> payload_;
  py::class_<Message<T>> msg_;
  py::class_<ReadFunctor<T>> reader_;
  py::class_<Recorder<T>, SysModel> recorder_;
};

//! Binds payload T under `name` (classes <name>MsgPayload, <name>Msg, <name>MsgReader,
//! <name>MsgRecorder); chain .field(...) for every field, in declaration order.
template <class T>
PayloadBinder<T> bindPayload(py::module_& m, const std::string& name, const char* doc = "") {
  return PayloadBinder<T>(m, name, doc);
}

}  // namespace gimbalkit::python

namespace pybind11::detail {
template <class T>
struct handle_type_name<gimbalkit::python::detail::TypedObject<T>> {
  static constexpr auto name = make_caster<T>::name;
};
}  // namespace pybind11::detail
