package ua.lab4.gles.engine.render

import org.joml.Matrix4f
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.gl.GlConstants
import ua.lab4.gles.engine.gl.GlException
import ua.lab4.gles.engine.gl.ShaderBuildException
import ua.lab4.gles.engine.lighting.LightingVariant
import ua.lab4.gles.engine.lighting.PhongTerms
import ua.lab4.gles.engine.lighting.ProbeReading
import ua.lab4.gles.engine.scene.LightingLab

/**
 * The one entry point both backends drive (GLSurfaceView.Renderer on Android, EGL/GLFW on the desktop):
 * [onSurfaceCreated] builds every GL object (again after a context loss, never lazily in a draw call),
 * [onSurfaceChanged] sets viewport and projection, [drawFrame] draws [lab]'s current scene at a time in seconds.
 * Steady-state frames allocate nothing and make no glGet* calls. Front faces are clockwise (glFrontFace(GL_CW)),
 * matching the mesh builder; back faces are culled.
 * If the shaders fail to build, or a GL call fails, [failure] holds the message and frames are cleared to
 * [ERROR_COLOR] (the whole frame: no scissor is left on) instead of staying black or crashing. A failed GL call is
 * retried by the next frame (fixed state set again, the GL objects rebuilt if they were never made); when that
 * frame draws, [failure] is null again — with or without a new surface. Shaders that do not build stay failed
 * until the next [onSurfaceCreated]. GL thread only.
 */
public class LightingRenderer(
    private val gl: Gl,
    /** The state drawn; touch and mode changes go to it on the GL thread. */
    public val lab: LightingLab = LightingLab(),
    /** highp in phong.frag (the tests use it); mediump otherwise, as shipped. */
    private val highPrecision: Boolean = false,
    /**
     * Size of the light point in pixels; the app passes ~10 dp for the screen's density. Drawn 15-256, narrowed to
     * the GL's GL_ALIASED_POINT_SIZE_RANGE (asked once per context): [LightPoint.drawnPixels].
     */
    lightPointPixels: Float = LightPoint.MIN_PIXELS
) {
    /** The size asked for, kept to the range every GL is given before its own range is known. */
    private val pointPixels = LightPoint.drawnPixels(lightPointPixels, Float.NaN, Float.NaN)
    private var gpu: GpuResources? = null

    /**
     * Width of the light's drop line in pixels, at least 1 (settable whenever the surface changes). Default: 0.15 of
     * the light point, at least 1.5 px: 1.5 dp beside the app's 10 dp point ([LightPoint]) on any density.
     */
    public var dropLinePixels: Float = (pointPixels * DEFAULT_LINE_PER_POINT).coerceAtLeast(MIN_LINE_PIXELS)
        set(value) {
            field = if (value.isFinite()) value.coerceIn(1f, MAX_LINE_PIXELS) else MIN_LINE_PIXELS
        }

    /** The clear colour last set (a context keeps it): set again only when it changes. */
    private var clearColor: FloatArray? = null

    private val drawer = SceneDrawer(gl, lab)

    /**
     * Light 1's quantities at the probed point (the whole reading with one light), filled in by every frame that
     * shows the probe ([probeShown]); GL thread.
     */
    public val probeTerms: PhongTerms get() = drawer.probeTerms

    /** Every light's quantities at the probed point and their sum, as [probeTerms] is filled; GL thread. */
    public val probeReading: ProbeReading get() = drawer.probe

    /** Whether the last frame drew a probe (then [probeTerms] are its numbers). */
    public val probeShown: Boolean get() = drawer.probeShown

    /** Why frames show [ERROR_COLOR] (shaders not built, or a GL call failed), or null when all is well. */
    public var failure: RenderFailure? = null
        private set

    /** Builds every GL object for a new context (first start or after a context loss). */
    public fun onSurfaceCreated() {
        gpu = null
        failure = null
        clearColor = null
        try {
            build()
        } catch (e: GlException) {
            fail(e)
        }
    }

    /** The context's fixed state, the GL objects, and the warm-up draw. */
    private fun build() {
        gl.glEnable(GlConstants.GL_DEPTH_TEST)
        gl.glDepthFunc(GlConstants.GL_LESS)
        gl.glEnable(GlConstants.GL_CULL_FACE)
        gl.glCullFace(GlConstants.GL_BACK)
        gl.glFrontFace(GlConstants.GL_CW)
        val resources = gpu ?: GpuResources(gl, lab.scenes, highPrecision, pointPixels)
        gpu = resources
        warmUp(resources)
    }

    /** The surface is now [width] × [height] pixels. */
    public fun onSurfaceChanged(width: Int, height: Int) {
        gl.glViewport(0, 0, width.coerceAtLeast(1), height.coerceAtLeast(1))
        lab.resize(width, height)
    }

    /**
     * Draws one frame of the current scene at [timeSeconds] (the animation clock, seconds). A GL error during the
     * frame (reported by [CheckedGl][ua.lab4.gles.engine.gl.CheckedGl]) stops drawing and sets [failure] instead
     * of crashing the GL thread; the frame shows [ERROR_COLOR]. After a failed GL call the next frame tries again
     * (it sets the fixed state again first) and clears [failure] when it draws; after shaders that did not build,
     * frames show [ERROR_COLOR] until the surface is created again.
     */
    public fun drawFrame(timeSeconds: Double) {
        try {
            if (failure?.kind == RenderFailure.Kind.GL_CALL) {
                clearColor = null
                gl.glDisable(GlConstants.GL_SCISSOR_TEST)
                build()
                failure = null
            }
            val resources = gpu
            if (resources == null) {
                clear(ERROR_COLOR)
            } else {
                drawScene(resources, timeSeconds)
            }
        } catch (e: GlException) {
            fail(e)
            clearAfterFailure()
        }
    }

    /** [drawFrame] at a Float time (tests, shots): fine for short times; the app's clock passes a Double. */
    public fun drawFrame(timeSeconds: Float): Unit = drawFrame(timeSeconds.toDouble())

    /** Turns the failing frame itself, all of it, to [ERROR_COLOR]; if even that fails, the next frame tries again. */
    private fun clearAfterFailure() {
        try {
            gl.glDisable(GlConstants.GL_SCISSOR_TEST)
            clear(ERROR_COLOR)
        } catch (_: GlException) {
            // The context is unusable; failure already says why.
        }
    }

    private fun drawScene(resources: GpuResources, timeSeconds: Double) {
        lab.update(timeSeconds)
        clear(BACKGROUND)
        drawer.draw(resources, lab.scene, lab.view, lab.projection, dropLinePixels)
    }

    /**
     * Draws every scene once into a 1×1 scissor right after the GL objects are built, so the driver compiles each
     * program for real now (drivers compile at first use) and no mode's first frame, nor the first after a switch,
     * stalls; with it each program one workbench switch away ([LightingVariant.neighbours]: Blinn-Phong, per vertex,
     * the ambient placement, a light added), so the first frame after such a switch does not stall either; then each
     * light's marker program and one probe arrow, since no scene draws a probe here and the marker program with the
     * depth test and culling off is a state of its own (on llvmpipe the first probed frame took 3-4 steady ones
     * before). The scissor is switched off again on every path (an error here must not leave the frame 1×1).
     * Surface creation (or a retry after a failure) only: it allocates.
     */
    private fun warmUp(resources: GpuResources) {
        gl.glEnable(GlConstants.GL_SCISSOR_TEST)
        try {
            gl.glScissor(0, 0, 1, 1)
            val view = Matrix4f()
            for (scene in lab.scenes.values) {
                drawer.draw(resources, scene, scene.camera.viewMatrix(view), lab.projection, dropLinePixels)
                for (v in scene.lighting.variant.neighbours()) {
                    drawer.warmVariant(resources, scene, v, view, lab.projection)
                }
            }
            drawer.warmMarkers(resources, view, lab.projection)
        } finally {
            gl.glDisable(GlConstants.GL_SCISSOR_TEST)
        }
    }

    private fun clear(color: FloatArray) {
        if (clearColor !== color) {
            gl.glClearColor(color[0], color[1], color[2], 1f)
            clearColor = color
        }
        gl.glClear(GlConstants.GL_COLOR_BUFFER_BIT or GlConstants.GL_DEPTH_BUFFER_BIT)
    }

    /**
     * Stops drawing and says why in [failure]. Shaders that do not build drop the GL objects; after a failed GL
     * call they are kept (a lost context brings a new surface, which rebuilds them) and the next frame retries.
     */
    private fun fail(e: GlException) {
        val kind = if (e is ShaderBuildException) RenderFailure.Kind.SHADERS else RenderFailure.Kind.GL_CALL
        failure = RenderFailure(kind, e.message ?: e.toString())
        if (kind == RenderFailure.Kind.SHADERS) gpu = null
    }

    /** Deletes the GL objects while their context is still current (desktop shutdown). */
    public fun release() {
        gpu?.close()
        gpu = null
    }

    public companion object {
        private const val DEFAULT_LINE_PER_POINT = 0.15f
        private const val MIN_LINE_PIXELS = 1.5f
        private const val MAX_LINE_PIXELS = 64f

        /** Probe arrows are this fraction of their distance from the eye: the same size on screen anywhere. */
        public const val ARROW_PER_DISTANCE: Float = SceneDrawer.ARROW_PER_DISTANCE

        /** Clear colour of a working frame: near black, so attenuated scenes fade into darkness. */
        public val BACKGROUND: FloatArray = floatArrayOf(0.02f, 0.02f, 0.03f)

        /** Clear colour when the shaders failed: a dark red that says "something is wrong", never plain black. */
        public val ERROR_COLOR: FloatArray = floatArrayOf(0.45f, 0.05f, 0.05f)
    }
}
