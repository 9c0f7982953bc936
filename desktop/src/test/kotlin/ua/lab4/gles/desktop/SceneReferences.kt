package ua.lab4.gles.desktop

import org.joml.Matrix4f
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.scene.PyramidScene

/**
 * Builds the [CpuReference] of [lab]'s current scene at [timeSeconds]. Model matrices are made here, not taken
 * from the scene: identity for every static object, a turn of speed·t about y for the pyramid — so the test also
 * checks that the pyramid is turned by speed·t.
 */
fun cpuReference(lab: LightingLab, timeSeconds: Float): CpuReference {
    val scene = lab.scene
    val items = scene.objects.map { obj ->
        val model = if (scene is PyramidScene && obj === scene.pyramid) {
            Matrix4f().rotationY(PyramidScene.SPEED_RADIANS_PER_SECOND * timeSeconds)
        } else {
            Matrix4f()
        }
        CpuReference.Item(obj.vertices, model, obj.color)
    }
    return CpuReference(lab.width, lab.height, lab.view, lab.projection, scene.camera.eye, scene.light, scene.lighting)
        .render(items)
}

/** Screen position (pixels, origin top-left) of the light, or null when it is not drawn. */
fun lightOnScreen(lab: LightingLab): FloatArray? {
    if (!lab.scene.drawsLight) return null
    val out = FloatArray(2)
    val light = org.joml.Vector3f(lab.scene.light)
    return if (ua.lab4.gles.engine.input.ScreenRay().project(
            lab.viewProjection,
            light,
            lab.width,
            lab.height,
            out
        )
    ) {
        out
    } else {
        null
    }
}

/** True when ([x], [y]) is within 1 px of the 15-px light point (half size 7.5). */
fun nearLightPoint(lab: LightingLab, x: Int, y: Int): Boolean {
    val p = lightOnScreen(lab) ?: return false
    return kotlin.math.abs(x + 0.5f - p[0]) <= 8.5f + 1f && kotlin.math.abs(y + 0.5f - p[1]) <= 8.5f + 1f
}

/** Modes and times the reference tests render. */
val REFERENCE_FRAMES = listOf(
    Mode.DIFFUSE to 0f,
    Mode.SPECULAR to 0f,
    Mode.PYRAMID to 0f,
    Mode.PYRAMID to 1.3f,
    Mode.NINE_CUBES to 0f
)
