package ua.lab4.gles.engine.render

import ua.lab4.gles.engine.gl.CompiledShader
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.gl.GlConstants
import ua.lab4.gles.engine.gl.Mesh
import ua.lab4.gles.engine.gl.ShaderSource
import ua.lab4.gles.engine.lighting.LightingVariant
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.scene.Scene

/**
 * Every GL object of the app for ONE context: a [LitProgram] per lighting variant met, a light-point program per
 * light over one marker mesh, and a
 * [Mesh] per scene object of every mode (all small: switching modes uploads nothing). [lightPointPixels] is drawn
 * within the context's GL_ALIASED_POINT_SIZE_RANGE, asked here once ([LightPoint.drawnPixels]). Built in
 * onSurfaceCreated; after a context loss a new instance is built and the old one is dropped, not closed (its ids
 * died with the context). GL thread only.
 */
internal class GpuResources(
    private val gl: Gl,
    scenes: Map<Mode, Scene>,
    private val highPrecision: Boolean,
    lightPointPixels: Float
) : AutoCloseable {
    private val programs = HashMap<LightingVariant, LitProgram>()

    /** lit.vert without defines, shared by every per-fragment variant: compiled once per context. */
    private val litVertex: CompiledShader

    /** The marker vertices and the compiled marker shaders the [points] share. */
    private val marker: Mesh
    private val pointShaders: PointProgram.Shaders

    /** A marker program per light (each keeps its light's uniforms); the first also draws the probe's arrows. */
    val points: List<PointProgram>

    /** Light 1's marker program, which also draws the probe's arrows. */
    val point: PointProgram get() = points[0]
    private val meshes: Map<Mode, List<Mesh>>

    init {
        val built = mutableListOf<AutoCloseable>()
        // Once per context, never in a frame: how large a point it draws (NaN stays if nothing is written: ignored).
        val range = FloatArray(2) { Float.NaN }
        gl.glGetFloatv(GlConstants.GL_ALIASED_POINT_SIZE_RANGE, range, 0)
        try {
            litVertex = CompiledShader(gl, GlConstants.GL_VERTEX_SHADER, ShaderSource.load("lit.vert")).also(built::add)
            for (variant in LightingVariant.TERM_SETS) program(variant)
            marker = PointProgram.markerMesh(gl).also(built::add)
            pointShaders = PointProgram.shaders(gl).also(built::add)
            val pixels = LightPoint.drawnPixels(lightPointPixels, range[0], range[1])
            points =
                List(LightingVariant.MAX_LIGHTS) { PointProgram(gl, pixels, marker, pointShaders).also(built::add) }
            meshes = scenes.mapValues { (_, scene) -> scene.objects.map { Mesh(gl, it.vertices).also(built::add) } }
        } catch (e: RuntimeException) {
            programs.values.forEach { it.close() }
            for (i in built.indices.reversed()) built[i].close()
            throw e
        }
    }

    /**
     * The program for [variant], linked the first time it is asked for (the modes' own term sets are linked in the
     * constructor; the renderer's warm-up asks for the rest ahead of any frame that needs them). A lookup after that
     * allocates nothing.
     */
    fun program(variant: LightingVariant): LitProgram =
        programs[variant] ?: LitProgram(gl, variant, highPrecision, litVertex).also { programs[variant] = it }

    /** The meshes of [mode]'s scene, in the order of its objects. */
    fun meshes(mode: Mode): List<Mesh> = meshes.getValue(mode)

    override fun close() {
        meshes.values.forEach { list -> list.forEach { it.close() } }
        points.forEach { it.close() }
        pointShaders.close()
        marker.close()
        programs.values.forEach { it.close() }
        litVertex.close()
    }
}
