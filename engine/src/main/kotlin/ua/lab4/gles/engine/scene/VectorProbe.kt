package ua.lab4.gles.engine.scene

import kotlin.math.abs
import org.joml.Matrix3f
import org.joml.Vector3d
import org.joml.Vector3f
import org.joml.Vector3fc
import ua.lab4.gles.engine.geometry.VertexLayout
import ua.lab4.gles.engine.lighting.LightingModel
import ua.lab4.gles.engine.lighting.PhongTerms
import ua.lab4.gles.engine.lighting.ProbeReading

/**
 * The workbench's vector probe: one point on one object of a scene, kept in that object's own coordinates, so it
 * stays on its point when the light moves and turns with the pyramid. [read] gives the Phong quantities there from
 * the same state the shader gets ([Scene.lighting], [Scene.light], the eye, the object's colour), computed by
 * [LightingModel]. Scratch objects are reused: [read], [worldPoint] and [worldNormal] allocate nothing. GL thread only.
 */
public class VectorProbe {
    /** Index into the scene's objects, or -1 while nothing is probed. */
    public var objectIndex: Int = -1
        private set

    /** Whether a point is probed. */
    public val active: Boolean get() = objectIndex >= 0

    private val localPoint = Vector3f()
    private val localNormal = Vector3f()
    private val normalMatrix = Matrix3f()
    private val worldPoint = Vector3f()
    private val worldNormal = Vector3f()
    private val pointD = Vector3d()
    private val normalD = Vector3d()
    private val reading = ProbeReading()
    private val eyeD = Vector3d()

    /**
     * Probes the point [point] with the face normal [normal] of object [index], both in object coordinates. The
     * normal is normalised in double precision (so a huge one does not overflow), a unit one is kept bit for bit
     * (saving and restoring give the same floats); a normal shorter than 1e-3 is an [IllegalArgumentException].
     */
    public fun place(index: Int, point: Vector3fc, normal: Vector3fc) {
        require(index >= 0 && point.isFinite && normal.isFinite) { "bad probe point" }
        val length = normalD.set(normal).length()
        require(length >= MIN_NORMAL) { "probe normal too short: $normal" }
        objectIndex = index
        localPoint.set(point)
        if (abs(length - 1.0) > UNIT_TOLERANCE) normalD.div(length)
        localNormal.set(normalD)
    }

    /** Removes the probe. */
    public fun clear() {
        objectIndex = -1
    }

    private var indexAtGestureStart = -1
    private val pointAtGestureStart = Vector3f()
    private val normalAtGestureStart = Vector3f()

    /** Remembers the probe as it is now (a gesture begins: [Scene.beginGesture]). */
    public fun markGestureStart() {
        indexAtGestureStart = objectIndex
        pointAtGestureStart.set(localPoint)
        normalAtGestureStart.set(localNormal)
    }

    /** Puts the probe back as [markGestureStart] found it (inactive if it was). */
    public fun returnToGestureStart() {
        objectIndex = indexAtGestureStart
        localPoint.set(pointAtGestureStart)
        localNormal.set(normalAtGestureStart)
    }

    /** The probed point in world space now (the object may have moved); valid only while [active]. */
    public fun worldPoint(
        scene: Scene
    ): Vector3fc = scene.objects[objectIndex].model.transformPosition(localPoint, worldPoint)

    /** The unit surface normal there, world space (the object's normal matrix applied). */
    public fun worldNormal(scene: Scene): Vector3fc =
        scene.objects[objectIndex].model.normal(normalMatrix).transform(localNormal, worldNormal).normalize()

    /**
     * Fills [into] with the formula's quantities at the probed point of [scene], light 1 alone (what the scene draws
     * when it has one light); false (untouched) when inactive.
     */
    public fun read(scene: Scene, into: PhongTerms): Boolean =
        read(scene, reading).also { if (it) into.set(reading.first) }

    /** Fills [into] with every light's quantities at the probed point and their sum; false (untouched) when inactive. */
    public fun read(scene: Scene, into: ProbeReading): Boolean {
        if (!active || objectIndex >= scene.objects.size) return false
        pointD.set(worldPoint(scene))
        normalD.set(worldNormal(scene))
        eyeD.set(scene.camera.eye)
        val surface = scene.surfaceColorOf(objectIndex)
        LightingModel.evaluateAll(scene.lighting, pointD, normalD, scene.lights, eyeD, surface, into)
        return true
    }

    /** The probe as floats for saving: empty when inactive, else index, point, normal. */
    public fun saveState(): FloatArray = if (!active) {
        FloatArray(0)
    } else {
        floatArrayOf(
            objectIndex.toFloat(),
            localPoint.x,
            localPoint.y,
            localPoint.z,
            localNormal.x,
            localNormal.y,
            localNormal.z
        )
    }

    /**
     * Restores [saveState]'s output for a scene of [objects]; anything malformed clears the probe: a wrong size,
     * non-finite numbers, no such object, or a point and normal that are not on a front face of that object
     * ([OnSurface]: a point in the air, past an edge, on the far side, or at Float.MAX_VALUE). The normal kept is
     * the face's own stored normal, bit for bit (as a pick stores it): a saved normal a little off its face (within
     * OnSurface's ~0.8°) is snapped to it, never kept as it was.
     */
    public fun restoreState(state: FloatArray, objects: List<SceneObject>) {
        clear()
        if (state.size != STATE_SIZE || state.any { !it.isFinite() }) return
        val index = state[0].toInt()
        if (index.toFloat() != state[0] || index !in objects.indices) return
        val normal = Vector3d(state[4].toDouble(), state[5].toDouble(), state[6].toDouble())
        val length = normal.length()
        if (length < MIN_NORMAL) return
        val point = Vector3f(state[1], state[2], state[3])
        val vertices = objects[index].vertices
        val face = OnSurface.faceAt(vertices, point, normal.div(length))
        if (face < 0) return
        val n = face + VertexLayout.NORMAL_OFFSET_FLOATS
        place(index, point, Vector3f(vertices[n], vertices[n + 1], vertices[n + 2]))
    }

    private companion object {
        const val STATE_SIZE = 7
        const val MIN_NORMAL = 1e-3
        const val UNIT_TOLERANCE = 1e-6
    }
}
