// SPDX-License-Identifier: MIT
#include "Objects.h"

#include "GlCheck.h"

#include <optional>
#include <vector>

namespace loamap::gl {

namespace {

GLuint genOne(void (*gen)(GLsizei, GLuint *)) {
    GLuint id = 0;
    gen(1, &id);
    return id;
}

} // namespace

void beginOpaqueFrame(int width, int height, const float c[4]) {
    glViewport(0, 0, width, height);
    glClearColor(c[0], c[1], c[2], c[3]);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    continueOpaqueFrame(width, height);
}

void continueOpaqueFrame(int width, int height) {
    glViewport(0, 0, width, height);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glDisable(GL_BLEND);
}

Buffer::Buffer(GLenum target) : Handle(genOne(glGenBuffers), true), mTarget(target) {}

void Buffer::bind() const { glBindBuffer(mTarget, id()); }

void Buffer::setData(const void *data, std::size_t bytes, GLenum usage) {
    bind();
    glBufferData(mTarget, static_cast<GLsizeiptr>(bytes), data, usage);
    LOAMAP_GL_CHECK("glBufferData");
    mSize = bytes;
}

void Buffer::setSubData(std::size_t offset, const void *data, std::size_t bytes) {
    bind();
    glBufferSubData(mTarget, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
    LOAMAP_GL_CHECK("glBufferSubData");
}

VertexArray::VertexArray() : Handle(genOne(glGenVertexArrays), true) {}

void VertexArray::bind() const { glBindVertexArray(id()); }

void VertexArray::unbind() { glBindVertexArray(0); }

void VertexArray::attribute(const Buffer &buffer, GLuint location, GLint components, GLenum type,
                            bool normalized, GLsizei stride, std::size_t offset) {
    bind();
    buffer.bind();
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, components, type, normalized ? GL_TRUE : GL_FALSE, stride,
                          reinterpret_cast<const void *>(offset));
    LOAMAP_GL_CHECK("glVertexAttribPointer");
}

void VertexArray::attributeInt(const Buffer &buffer, GLuint location, GLint components, GLenum type,
                               GLsizei stride, std::size_t offset) {
    bind();
    buffer.bind();
    glEnableVertexAttribArray(location);
    glVertexAttribIPointer(location, components, type, stride,
                           reinterpret_cast<const void *>(offset));
    LOAMAP_GL_CHECK("glVertexAttribIPointer");
}

void Mesh::upload(const void *vertexData, std::size_t vertexBytes, GLsizei stride,
                  std::span<const VertexAttribute> layout,
                  std::span<const std::uint32_t> triangleIndices, GLenum usage) {
    if (!vao) {
        vao = VertexArray();
        vertices = Buffer(GL_ARRAY_BUFFER);
        indices = Buffer(GL_ELEMENT_ARRAY_BUFFER);
    }
    vao.bind();
    vertices.setData(vertexData, vertexBytes, usage);
    for (const VertexAttribute &a : layout) {
        if (a.read == VertexRead::Integer)
            vao.attributeInt(vertices, a.location, a.components, a.type, stride, a.offset);
        else
            vao.attribute(vertices, a.location, a.components, a.type,
                          a.read == VertexRead::Normalized, stride, a.offset);
    }
    indices.setData(triangleIndices.data(), triangleIndices.size_bytes(), usage);
    VertexArray::unbind();
    indexCount = GLsizei(triangleIndices.size());
}

Texture::Texture() : Handle(genOne(glGenTextures), true) {}

void Texture::bind(GLuint unit) const {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, id());
}

void Texture::image2D(GLint internalFormat, GLsizei width, GLsizei height, GLenum format,
                      GLenum type, const void *pixels) {
    bind(0);
    glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, width, height, 0, format, type, pixels);
    LOAMAP_GL_CHECK("glTexImage2D");
}

void Texture::setFilter(GLenum minFilter, GLenum magFilter) {
    bind(0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
}

void Texture::setWrap(GLenum wrapS, GLenum wrapT) {
    bind(0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrapS));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrapT));
}

void Texture::setDepthCompare() {
    bind(0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
}

void Texture::subImageRows(GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                           const void *pixels) {
    bind(0);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y, width, height, format, type, pixels);
    LOAMAP_GL_CHECK("glTexSubImage2D");
}

void Texture::setTightUnpacking() { glPixelStorei(GL_UNPACK_ALIGNMENT, 1); }

Renderbuffer::Renderbuffer(GLenum internalFormat, GLsizei width, GLsizei height)
    : Handle(genOne(glGenRenderbuffers), true) {
    glBindRenderbuffer(GL_RENDERBUFFER, id());
    glRenderbufferStorage(GL_RENDERBUFFER, internalFormat, width, height);
    LOAMAP_GL_CHECK("glRenderbufferStorage");
}

Framebuffer::Framebuffer() : Handle(genOne(glGenFramebuffers), true) {}

void Framebuffer::bind(GLenum target) const { glBindFramebuffer(target, id()); }

void Framebuffer::attach(GLenum attachment, const Renderbuffer &rb) {
    bind();
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb.id());
}

void Framebuffer::attach(GLenum attachment, const Texture &tex) {
    bind();
    glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, tex.id(), 0);
}

void Framebuffer::depthOnly() {
    bind();
    const GLenum none = GL_NONE;
    glDrawBuffers(1, &none);
    glReadBuffer(GL_NONE);
}

Result<void> Framebuffer::checkComplete() const {
    bind();
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE) return {};
    return fail(ErrorCode::Environment,
                "framebuffer incomplete (status 0x" + std::to_string(status) + ")");
}

namespace {

std::string infoLog(GLuint object, bool isProgram) {
    GLint length = 0;
    if (isProgram)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    if (length <= 0) return {};
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    if (isProgram)
        glGetProgramInfoLog(object, length, nullptr, log.data());
    else
        glGetShaderInfoLog(object, length, nullptr, log.data());
    return log.data();
}

// Empty when the shader compiled (the program linked); else the driver's log, the object deleted.
std::optional<std::string> failureLog(GLuint object, bool isProgram) {
    GLint ok = GL_FALSE;
    if (isProgram)
        glGetProgramiv(object, GL_LINK_STATUS, &ok);
    else
        glGetShaderiv(object, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return std::nullopt;
    std::string log = infoLog(object, isProgram);
    if (isProgram)
        glDeleteProgram(object);
    else
        glDeleteShader(object);
    return log;
}

Result<GLuint> compile(std::string_view program, GLenum stage, std::string_view source) {
    GLuint shader = glCreateShader(stage);
    if (shader == 0) return fail(ErrorCode::Environment, "glCreateShader failed (no GL context?)");
    const char *text = source.data();
    GLint length = static_cast<GLint>(source.size());
    glShaderSource(shader, 1, &text, &length);
    glCompileShader(shader);
    if (auto log = failureLog(shader, false))
        return fail(ErrorCode::Shader,
                    std::string("shader program '") + std::string(program) +
                        "': " + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                        " stage failed to compile:\n" + *log);
    return shader;
}

} // namespace

Result<Program> Program::build(std::string_view name, std::string_view vertexSource,
                               std::string_view fragmentSource,
                               const std::vector<const char *> &feedbackVaryings) {
    auto vs = compile(name, GL_VERTEX_SHADER, vertexSource);
    if (!vs) return tl::unexpected(vs.error());
    auto fs = compile(name, GL_FRAGMENT_SHADER, fragmentSource);
    if (!fs) {
        glDeleteShader(*vs);
        return tl::unexpected(fs.error());
    }
    GLuint id = glCreateProgram();
    glAttachShader(id, *vs);
    glAttachShader(id, *fs);
    if (!feedbackVaryings.empty())
        glTransformFeedbackVaryings(id, GLsizei(feedbackVaryings.size()), feedbackVaryings.data(),
                                    GL_INTERLEAVED_ATTRIBS);
    glLinkProgram(id);
    glDeleteShader(*vs);
    glDeleteShader(*fs);
    if (auto log = failureLog(id, true))
        return fail(ErrorCode::Shader,
                    "shader program '" + std::string(name) + "' failed to link:\n" + *log);
    return Program(id, std::string(name));
}

void Program::use() const { glUseProgram(id()); }

GLint Program::uniform(const char *name) const {
    auto it = mUniforms.find(name);
    if (it != mUniforms.end()) return it->second;
    GLint loc = glGetUniformLocation(id(), name);
    mUniforms.emplace(name, loc);
    return loc;
}

void Program::set(const char *name, int value) const { glUniform1i(uniform(name), value); }
void Program::set(const char *name, float value) const { glUniform1f(uniform(name), value); }
void Program::set(const char *name, const glm::vec2 &v) const {
    glUniform2f(uniform(name), v.x, v.y);
}
void Program::set(const char *name, const glm::vec3 &v) const {
    glUniform3f(uniform(name), v.x, v.y, v.z);
}
void Program::set(const char *name, const glm::vec4 &v) const {
    glUniform4f(uniform(name), v.x, v.y, v.z, v.w);
}
void Program::set(const char *name, const glm::mat4 &m) const {
    glUniformMatrix4fv(uniform(name), 1, GL_FALSE, &m[0][0]);
}
void Program::setFloatArray(const char *name, const float *values, int count) const {
    glUniform1fv(uniform(name), count, values);
}
void Program::setVec3Array(const char *name, const float *values, int count) const {
    glUniform3fv(uniform(name), count, values);
}
void Program::setVec4Array(const char *name, const float *values, int count) const {
    glUniform4fv(uniform(name), count, values);
}
void Program::setTexture(const char *name, const Texture &texture, GLuint unit) const {
    glUniform1i(uniform(name), GLint(unit));
    texture.bind(unit);
}

GLint Program::uniformOffset(const char *name) const {
    GLuint index = GL_INVALID_INDEX;
    glGetUniformIndices(id(), 1, &name, &index);
    if (index == GL_INVALID_INDEX) return -1;
    GLint offset = -1;
    glGetActiveUniformsiv(id(), 1, &index, GL_UNIFORM_OFFSET, &offset);
    return offset;
}

GLuint Program::uniformBlock(const char *name) const { return glGetUniformBlockIndex(id(), name); }

} // namespace loamap::gl
