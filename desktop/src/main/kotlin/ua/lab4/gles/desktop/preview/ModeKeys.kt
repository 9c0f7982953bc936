package ua.lab4.gles.desktop.preview

import org.lwjgl.glfw.GLFW.GLFW_KEY_1
import ua.lab4.gles.engine.scene.LightPlacement
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.scene.SceneTraits

/**
 * The preview's per-mode keys and words, each from the one fact it follows (no per-mode table here): the key that
 * picks a mode is 1-4 in menu ([Mode]) order, its title is [Mode.title], and what a drag does is the scene's
 * [SceneTraits] (a dragged light or the flying camera the light sits at).
 */
object ModeKeys {
    /** 1 for the first mode of the menu, 2 for the next… (GLFW's digit keys are consecutive). */
    fun key(mode: Mode): Int = GLFW_KEY_1 + mode.ordinal

    /** The mode [key] picks, or null. */
    fun mode(key: Int): Mode? = Mode.entries.firstOrNull { key(it) == key }

    /** What a drag does (what the right edge strip adjusts is the scene's own too: [PreviewTitle]). */
    fun gestures(traits: SceneTraits): String = when (traits.light) {
        LightPlacement.DRAGGED -> "drag: move light"
        LightPlacement.AT_CAMERA -> "drag ←→ turn, ↑↓ fly"
    }
}
