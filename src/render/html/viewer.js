'use strict';
// viewer.js: the page's 3D view — a small WebGL2 renderer. Flat-shaded triangle meshes, one
// colour and opacity per draw, line boxes, an orbit camera, and picking by id through an
// offscreen framebuffer.

// 4x4 matrices, column-major as WebGL takes them.
const Mat4 = {
  identity() {
    const m = new Float32Array(16);
    m[0] = m[5] = m[10] = m[15] = 1;
    return m;
  },
  multiply(a, b) {
    const m = new Float32Array(16);
    for (let c = 0; c < 4; ++c)
      for (let r = 0; r < 4; ++r) {
        let s = 0;
        for (let k = 0; k < 4; ++k) s += a[k * 4 + r] * b[c * 4 + k];
        m[c * 4 + r] = s;
      }
    return m;
  },
  perspective(fovy, aspect, near, far) {
    const f = 1 / Math.tan(fovy / 2), m = new Float32Array(16);
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (far + near) / (near - far);
    m[11] = -1;
    m[14] = (2 * far * near) / (near - far);
    return m;
  },
  lookAt(eye, target, up) {
    const z = Vec3.normalize(Vec3.sub(eye, target));
    const x = Vec3.normalize(Vec3.cross(up, z));
    const y = Vec3.cross(z, x);
    return new Float32Array([x[0], y[0], z[0], 0, x[1], y[1], z[1], 0, x[2], y[2], z[2], 0,
      -Vec3.dot(x, eye), -Vec3.dot(y, eye), -Vec3.dot(z, eye), 1]);
  },
  translation(v) {
    const m = Mat4.identity();
    m[12] = v[0];
    m[13] = v[1];
    m[14] = v[2];
    return m;
  },
  scaling(v) {
    const m = Mat4.identity();
    m[0] = v[0];
    m[5] = v[1];
    m[10] = v[2];
    return m;
  },
  // A right-handed turn of `radians` about the unit vector `axis` (Rodrigues).
  rotation(axis, radians) {
    const [x, y, z] = axis, c = Math.cos(radians), s = Math.sin(radians), t = 1 - c;
    return new Float32Array([t * x * x + c, t * x * y + s * z, t * x * z - s * y, 0,
      t * x * y - s * z, t * y * y + c, t * y * z + s * x, 0,
      t * x * z + s * y, t * y * z - s * x, t * z * z + c, 0, 0, 0, 0, 1]);
  },
  apply(m, p) {
    const v = [0, 0, 0, 0];
    for (let r = 0; r < 4; ++r) v[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
    return v;
  },
};

const Vec3 = {
  add: (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]],
  sub: (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]],
  scale: (a, s) => [a[0] * s, a[1] * s, a[2] * s],
  dot: (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2],
  cross: (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]],
  normalize(a) {
    const l = Math.hypot(a[0], a[1], a[2]) || 1;
    return [a[0] / l, a[1] / l, a[2] / l];
  },
  lerp: (a, b, t) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t],
};

const kVertexShader = `#version 300 es
in vec3 position;
uniform mat4 model, view, projection;
out vec3 viewPosition;
void main() {
  vec4 p = view * model * vec4(position, 1.0);
  viewPosition = p.xyz;
  gl_Position = projection * p;
}`;

// Flat shading without normals: the face normal from the screen-space derivatives of the
// position; both sides lit alike, since model files do not agree on a winding.
const kFragmentShader = `#version 300 es
precision highp float;
in vec3 viewPosition;
uniform vec4 colour;
uniform bool unlit;
out vec4 outColour;
void main() {
  if (unlit) { outColour = colour; return; }
  vec3 n = normalize(cross(dFdx(viewPosition), dFdy(viewPosition)));
  float light = abs(dot(n, normalize(vec3(0.35, 0.55, 1.0))));
  outColour = vec4(colour.rgb * (0.45 + 0.55 * light), colour.a);
}`;

class Viewer {
  constructor(canvas) {
    this.canvas = canvas;
    const gl = canvas.getContext('webgl2', { antialias: true, preserveDrawingBuffer: true });
    if (!gl) throw new Error('this browser has no WebGL2');
    this.gl = gl;
    this.program = this.link(kVertexShader, kFragmentShader);
    this.loc = {};
    for (const name of ['model', 'view', 'projection', 'colour', 'unlit'])
      this.loc[name] = gl.getUniformLocation(this.program, name);
    this.meshes = [];
    this.box = this.upload(new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,
      0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]),
    new Uint16Array([0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7]));
    this.camera = { target: [0, 0, 0], distance: 3, yaw: -0.6, pitch: 0.45, up: 'y' };
    this.fov = Math.PI / 5;
    this.pickBuffer = null;
  }

  link(vs, fs) {
    const gl = this.gl, program = gl.createProgram();
    for (const [type, source] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
      const s = gl.createShader(type);
      gl.shaderSource(s, source);
      gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
      gl.attachShader(program, s);
    }
    gl.bindAttribLocation(program, 0, 'position');
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
    return program;
  }

  // positions: Float32Array of x, y, z; indices: Uint16Array or Uint32Array. Returns a mesh id.
  upload(positions, indices) {
    const gl = this.gl, vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const vb = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, vb);
    gl.bufferData(gl.ARRAY_BUFFER, positions, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    const ib = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    this.meshes.push({ vao, count: indices.length,
      type: indices instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT });
    return this.meshes.length - 1;
  }

  upVector() { return this.camera.up === 'z' ? [0, 0, 1] : [0, 1, 0]; }

  eye() {
    const c = this.camera, cp = Math.cos(c.pitch), sp = Math.sin(c.pitch);
    const d = [cp * Math.sin(c.yaw), sp, cp * Math.cos(c.yaw)];  // y up
    const dir = c.up === 'z' ? [d[0], -d[2], d[1]] : d;
    return Vec3.add(c.target, Vec3.scale(dir, c.distance));
  }

  // Frames the sphere (centre, radius) from the default direction.
  fit(centre, radius) {
    Object.assign(this.camera, { target: centre.slice(), yaw: -0.6, pitch: 0.45,
      distance: (radius || 1) / Math.sin(this.fov / 2) * 1.05 });
  }

  matrices(aspect) {
    const c = this.camera;
    // A view narrower than it is high (side by side) keeps the horizontal angle of a square
    // one, so that what fit() framed stays whole.
    const fovy = aspect >= 1 ? this.fov : 2 * Math.atan(Math.tan(this.fov / 2) / aspect);
    return {
      view: Mat4.lookAt(this.eye(), c.target, this.upVector()),
      projection: Mat4.perspective(fovy, aspect, c.distance / 100, c.distance * 10),
    };
  }

  resize() {
    const dpr = window.devicePixelRatio || 1, c = this.canvas;
    const w = Math.max(1, Math.round(c.clientWidth * dpr)), h = Math.max(1, Math.round(c.clientHeight * dpr));
    if (c.width !== w || c.height !== h) {
      c.width = w;
      c.height = h;
    }
  }

  // The viewports: one, or two side by side.
  viewports(count) {
    const w = this.canvas.width, h = this.canvas.height;
    if (count === 1) return [[0, 0, w, h]];
    const half = Math.floor(w / 2);
    return [[0, 0, half, h], [half, 0, w - half, h]];
  }

  // scenes: one list of draws per viewport. A draw is {mesh, matrix, colour: [r, g, b, a],
  // lines: bool, pick: id or 0}. Opaque draws first, then the see-through ones without depth
  // writes, so that ghosts never hide what is behind them.
  draw(scenes) {
    const gl = this.gl;
    this.resize();
    gl.disable(gl.SCISSOR_TEST);
    gl.clearColor(0.98, 0.984, 0.988, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.SCISSOR_TEST);
    this.viewports(scenes.length).forEach((vp, i) => {
      gl.viewport(...vp);
      gl.scissor(...vp);
      gl.clear(gl.DEPTH_BUFFER_BIT);
      this.drawList(scenes[i], vp[2] / vp[3], false);
    });
    gl.disable(gl.SCISSOR_TEST);
  }

  drawList(list, aspect, picking) {
    const gl = this.gl, m = this.matrices(aspect);
    gl.useProgram(this.program);
    gl.uniformMatrix4fv(this.loc.view, false, m.view);
    gl.uniformMatrix4fv(this.loc.projection, false, m.projection);
    gl.enable(gl.DEPTH_TEST);
    const opaque = list.filter(d => d.colour[3] >= 1 && !d.lines);
    const rest = picking ? [] : list.filter(d => d.colour[3] < 1 || d.lines);
    gl.disable(gl.BLEND);
    gl.depthMask(true);
    for (const d of opaque) {
      if (picking && !d.pick) continue;
      const colour = picking ? [(d.pick & 255) / 255, ((d.pick >> 8) & 255) / 255, ((d.pick >> 16) & 255) / 255, 1] : d.colour;
      this.drawOne(d, colour, picking);
    }
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    gl.depthMask(false);
    for (const d of rest) this.drawOne(d, d.colour, d.lines);
    gl.depthMask(true);
    gl.disable(gl.BLEND);
  }

  drawOne(d, colour, unlit) {
    const gl = this.gl, mesh = this.meshes[d.mesh];
    gl.uniformMatrix4fv(this.loc.model, false, d.matrix);
    gl.uniform4fv(this.loc.colour, colour);
    gl.uniform1i(this.loc.unlit, unlit ? 1 : 0);
    gl.bindVertexArray(mesh.vao);
    gl.drawElements(d.lines ? gl.LINES : gl.TRIANGLES, mesh.count, mesh.type, 0);
    gl.bindVertexArray(null);
  }

  // A line box from corner lo to corner hi.
  boxDraw(lo, hi, colour) {
    const size = Vec3.sub(hi, lo).map(s => Math.max(s, 1e-6));
    return { mesh: this.box, matrix: Mat4.multiply(Mat4.translation(lo), Mat4.scaling(size)),
      colour, lines: true, pick: 0 };
  }

  // The pick id under the canvas pixel (x, y) in CSS pixels from the top left, 0 for none.
  pick(scenes, x, y) {
    const gl = this.gl, dpr = window.devicePixelRatio || 1;
    const px = Math.floor(x * dpr), py = this.canvas.height - 1 - Math.floor(y * dpr);
    const w = this.canvas.width, h = this.canvas.height;
    if (!this.pickBuffer || this.pickBuffer.w !== w || this.pickBuffer.h !== h) {
      const fb = gl.createFramebuffer(), colour = gl.createRenderbuffer(), depth = gl.createRenderbuffer();
      gl.bindRenderbuffer(gl.RENDERBUFFER, colour);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, w, h);
      gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, w, h);
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, colour);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
      this.pickBuffer = { fb, w, h };
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.pickBuffer.fb);
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    const vps = this.viewports(scenes.length);
    const i = vps.findIndex(vp => px >= vp[0] && px < vp[0] + vp[2]);
    let id = 0;
    if (i >= 0) {
      gl.viewport(...vps[i]);
      this.drawList(scenes[i], vps[i][2] / vps[i][3], true);
      const pixel = new Uint8Array(4);
      gl.readPixels(px, py, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      id = pixel[0] | (pixel[1] << 8) | (pixel[2] << 16);
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return id;
  }

  // Where the world point p lands, in CSS pixels from the canvas's top left, in viewport `i`
  // of `count`.
  project(p, i = 0, count = 1) {
    const dpr = window.devicePixelRatio || 1, vp = this.viewports(count)[i];
    const m = this.matrices(vp[2] / vp[3]);
    const v = Mat4.apply(Mat4.multiply(m.projection, m.view), p);
    const x = vp[0] + (v[0] / v[3] * 0.5 + 0.5) * vp[2], y = (v[1] / v[3] * 0.5 + 0.5) * vp[3];
    return [x / dpr, (this.canvas.height - y) / dpr];
  }

  // Mouse and wheel: drag turns, shift or right drag pans, the wheel zooms; a click without a
  // drag calls onClick(x, y) in CSS pixels.
  attachControls(onChange, onClick) {
    const c = this.canvas;
    let drag = null;
    c.addEventListener('contextmenu', e => e.preventDefault());
    c.addEventListener('pointerdown', e => {
      drag = { x: e.clientX, y: e.clientY, moved: false, pan: e.shiftKey || e.button === 2 };
      c.setPointerCapture(e.pointerId);
    });
    c.addEventListener('pointermove', e => {
      if (!drag) return;
      const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 2) drag.moved = true;
      if (!drag.moved) return;
      drag.x = e.clientX;
      drag.y = e.clientY;
      const cam = this.camera;
      if (drag.pan) {
        const m = this.matrices(1).view, k = cam.distance * 2 * Math.tan(this.fov / 2) / c.clientHeight;
        const right = [m[0], m[4], m[8]], up = [m[1], m[5], m[9]];
        cam.target = Vec3.add(cam.target, Vec3.add(Vec3.scale(right, -dx * k), Vec3.scale(up, dy * k)));
      } else {
        cam.yaw -= dx * 0.01;
        cam.pitch = Math.max(-1.55, Math.min(1.55, cam.pitch + dy * 0.01));
      }
      onChange();
    });
    c.addEventListener('pointerup', e => {
      if (drag && !drag.moved) {
        const r = c.getBoundingClientRect();
        onClick(e.clientX - r.left, e.clientY - r.top);
      }
      drag = null;
    });
    c.addEventListener('wheel', e => {
      e.preventDefault();
      this.camera.distance *= Math.exp(e.deltaY * 0.001);
      onChange();
    }, { passive: false });
  }
}
