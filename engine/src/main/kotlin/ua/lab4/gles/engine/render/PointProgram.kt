package ua.lab4.gles.engine.render

import kotlin.math.atan2
import kotlin.math.sqrt
import org.joml.Matrix4f
import org.joml.Matrix4fc
import org.joml.Quaternionf
import org.joml.Vector3dc
import org.joml.Vector3fc
import ua.lab4.gles.engine.geometry.VertexLayout
import ua.lab4.gles.engine.gl.CompiledShader
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.gl.GlConstants
import ua.lab4.gles.engine.gl.GlException
import ua.lab4.gles.engine.gl.Mesh
import ua.lab4.gles.engine.gl.ShaderProgram
import ua.lab4.gles.engine.gl.ShaderSource

/**
 * Flat-coloured markers (point.vert + point.frag), all from one vertex array:
 * - the light source, so it reads as "above": a round point of [pointPixels] (already within the GL's point size
 *   range: [LightPoint.drawnPixels]) in the light's own colour, a drop line from the surface (y = 0) up to it — a
 *   ribbon turned to the eye, at least the width asked for in pixels, not a 1-pixel GL_LINES hairline — and a smaller mark where the line meets the surface (two draw calls,
 *   depth-tested like the scene, so the line disappears inside objects; pulled towards the eye just enough that
 *   the surface's slope never cuts into the mark, at any depth-buffer precision);
 * - the vector probe's arrows: a unit arrow along +y (two crossed flat ribbons with a head, so it has width from
 *   any side but end-on) placed, turned and scaled per arrow, drawn over the scene.
 * [begin] takes the pixel to keep clear ("hole", window coordinates): no marker fragment is written within its
 * radius, so the probed pixel always shows the lit surface. Uniforms are sent only when they change
 * ([UniformCache]); no allocation per frame. The [marker] vertices ([markerMesh]) are shared: each light has a
 * program of its own over them (a program keeps its light's uniforms, so a steady frame sends none), and the caller
 * owns and closes the mesh. GL thread only.
 */
internal class PointProgram(gl: Gl, pointPixels: Float, private val marker: Mesh, shaders: Shaders) :
    CameraProgram(gl, link(gl, shaders)) {
    private val color = program.uniform(COLOR)
    private val hole = program.uniform(HOLE)
    private val pull = program.uniform(PULL)
    private val lineTop = program.uniform(LINE_TOP)
    private val topWidth = program.uniform(TOP_WIDTH)
    private val footRadiusPixels = pointPixels * FOOT_RADIUS
    private val lightRadiusPixels = pointPixels * 0.5f
    private val transform = Matrix4f()
    private val turn = Quaternionf()
    private val holeValue = org.joml.Vector3f()

    /** Radius of the kept-clear hole around a probed pixel, pixels. */
    val holePixels: Float = (pointPixels * HOLE_PER_POINT).coerceAtLeast(MIN_HOLE_PIXELS)

    init {
        program.use()
        gl.glUniform1f(program.uniform(POINT_SIZE), pointPixels)
    }

    /**
     * Makes the program current for this frame's markers; the pixel around window point ([holeX], [holeY]) (origin
     * bottom-left, as gl_FragCoord) is kept clear when [keepClear], else nothing is. Binds the [marker] vertices
     * unless [bound] says another marker program of this frame already did.
     */
    @Suppress("LongParameterList")
    fun begin(
        viewMatrix: Matrix4fc,
        projectionMatrix: Matrix4fc,
        keepClear: Boolean,
        holeX: Float,
        holeY: Float,
        bound: Boolean = false
    ) {
        useCamera(viewMatrix, projectionMatrix)
        if (keepClear) holeValue.set(holeX, holeY, holePixels) else holeValue.set(0f)
        uniforms.vector3(hole, holeValue, Vec3Slot.HOLE.ordinal)
        if (!bound) marker.bind()
    }

    /**
     * Draws the light at [position] in [lightColor] (0-1), with its drop line [linePixels] wide and its surface
     * mark, seen from [eye]; [pixelWorld] is the size of a pixel in world units at distance 1 from the eye
     * (2 / (projection's m11 × view height)). After [begin].
     */
    fun drawLight(position: Vector3fc, lightColor: Vector3fc, eye: Vector3fc, pixelWorld: Float, linePixels: Float) {
        val height = (position.y() - SURFACE_LIFT).coerceAtLeast(MIN_HEIGHT)
        val dx = eye.x() - position.x()
        val dz = eye.z() - position.z()
        val footY = eye.y() - SURFACE_LIFT
        val footDistance = sqrt(dx * dx + footY * footY + dz * dz)
        val topDistance = eye.distance(position)
        // World width for linePixels at the foot's distance; the top's is scaled for its own (uTopWidth).
        val width = linePixels * pixelWorld * footDistance
        val turn = if (dx * dx + dz * dz > MIN_HEIGHT * MIN_HEIGHT) atan2(dx, dz) else 0f
        transform.translation(position.x(), SURFACE_LIFT, position.z()).rotateY(turn).scale(width, height, 1f)
        uniforms.matrix4(model, transform, MODEL)
        uniforms.vector3(color, lightColor, Vec3Slot.COLOR.ordinal)
        uniforms.scalar(pull, pullFraction(footY / footDistance, pixelWorld), FloatSlot.PULL.ordinal)
        val gap = LINE_GAP * lightRadiusPixels * pixelWorld * topDistance
        uniforms.scalar(lineTop, (1f - gap / height).coerceIn(0f, 1f), FloatSlot.LINE_TOP.ordinal)
        val ratio = topDistance / footDistance
        val topScale = if (ratio.isFinite()) ratio.coerceIn(0f, MAX_TOP_WIDTH) else 1f
        uniforms.scalar(topWidth, topScale, FloatSlot.TOP_WIDTH.ordinal)
        marker.drawBound(GlConstants.GL_TRIANGLES, 0, RIBBON_VERTICES)
        marker.drawBound(GlConstants.GL_POINTS, RIBBON_VERTICES, 2)
    }

    /**
     * How far towards the eye (a fraction of the distance) the foot mark must come to stay whole: a disc of radius
     * r facing the screen, on a surface seen at a grazing angle g (sin g = [sinGrazing]), has its lower rim r·cot g
     * nearer than its centre; twice that, so the rim clears the surface by a margin many depth steps deep.
     */
    private fun pullFraction(sinGrazing: Float, pixelWorld: Float): Float {
        val sin = if (sinGrazing.isFinite()) sinGrazing.coerceIn(MIN_SIN_GRAZING, 1f) else 1f
        val cot = sqrt(1f - sin * sin) / sin
        val fraction = PULL_MARGIN * footRadiusPixels * pixelWorld * cot
        return if (fraction.isFinite()) fraction.coerceIn(0f, MAX_PULL) else 0f
    }

    /**
     * Draws an arrow of [length] (world units) from [origin] along the unit [direction] in [arrowColor]; after
     * [begin], with depth test and culling off (the caller's frame sets that once for all arrows).
     */
    fun drawArrow(origin: Vector3fc, direction: Vector3dc, length: Float, arrowColor: Vector3fc) {
        turn.rotationTo(0f, 1f, 0f, direction.x().toFloat(), direction.y().toFloat(), direction.z().toFloat())
        transform.translation(origin).rotate(turn).scale(length)
        uniforms.matrix4(model, transform, MODEL)
        uniforms.vector3(color, arrowColor, Vec3Slot.COLOR.ordinal)
        marker.drawBound(GlConstants.GL_TRIANGLES, ARROW_FIRST, ARROW_VERTICES)
    }

    /** The compiled marker shaders the programs of a context share. */
    class Shaders(val vertex: CompiledShader, val fragment: CompiledShader) : AutoCloseable {
        override fun close() {
            vertex.close()
            fragment.close()
        }
    }

    /** [UniformCache] slots per kind: a value's slot is its ordinal (the mat4 ones are [CameraProgram]'s). */
    private enum class Vec3Slot { COLOR, HOLE }
    private enum class FloatSlot { PULL, LINE_TOP, TOP_WIDTH }

    companion object {
        /** The guide starts this far above y = 0, so it does not z-fight with the surface. */
        const val SURFACE_LIFT = LightPoint.SURFACE_LIFT
        private const val MIN_HEIGHT = 1e-4f
        private const val HOLE_PER_POINT = 0.25f
        private const val MIN_HOLE_PIXELS = 4f
        private const val MAX_TOP_WIDTH = 100f

        /** The ribbon stops this part of the light's radius below its centre. */
        private const val LINE_GAP = 0.5f

        /**
         * Radius of the foot mark's disc as a part of the point size: point.frag discards past [DISC] of the
         * point's half size (0.55: the axis pixels always stay; ShaderNamesTest keeps the two equal).
         */
        internal const val DISC = 0.55f
        private const val FOOT_RADIUS = 0.5f * DISC
        private const val PULL_MARGIN = 2f
        private const val MIN_SIN_GRAZING = 0.05f
        private const val MAX_PULL = 0.5f
        private const val RIBBON_VERTICES = 6

        private const val ARROW_FIRST = RIBBON_VERTICES + 2
        private const val ARROW_VERTICES = 18

        /** point.vert and point.frag compiled once per context for every [PointProgram] (the caller closes them). */
        fun shaders(gl: Gl): Shaders {
            val vertex = CompiledShader(gl, GlConstants.GL_VERTEX_SHADER, ShaderSource.load("point.vert"))
            val fragment = try {
                CompiledShader(gl, GlConstants.GL_FRAGMENT_SHADER, ShaderSource.load("point.frag"))
            } catch (e: GlException) {
                vertex.close()
                throw e
            }
            return Shaders(vertex, fragment)
        }

        /** The marker vertices every [PointProgram] of a context draws from (the caller closes it). */
        fun markerMesh(gl: Gl): Mesh = Mesh(gl, MarkerVertices.DATA, GlConstants.GL_POINTS)

        /** point.vert + point.frag, with every uniform this class sets. */
        private fun link(gl: Gl, shaders: Shaders) = ShaderProgram(
            gl,
            shaders.vertex,
            shaders.fragment,
            mapOf("vPosition" to VertexLayout.POSITION_LOCATION, "vMarker" to VertexLayout.NORMAL_LOCATION),
            CAMERA_UNIFORMS + listOf(POINT_SIZE, COLOR, HOLE, PULL, LINE_TOP, TOP_WIDTH)
        )

        // The uniforms of point.vert and point.frag: each name written once.
        private const val POINT_SIZE = "uPointSize"
        private const val COLOR = "vColor"
        private const val HOLE = "uHole"
        private const val PULL = "uPull"
        private const val LINE_TOP = "uLineTop"
        private const val TOP_WIDTH = "uTopWidth"
    }
}
