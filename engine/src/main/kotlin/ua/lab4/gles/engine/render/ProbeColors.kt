package ua.lab4.gles.engine.render

import org.joml.Vector3f
import org.joml.Vector3fc

/**
 * The probe arrows' colours (the app's and the README's legend name them, the report labels them): N white, L yellow,
 * R pink (Blinn-Phong: H violet in its place), V cyan.
 */
public object ProbeColors {
    /** N, the surface normal. */
    public val NORMAL: Vector3fc = Vector3f(1f, 1f, 1f)

    /** L, towards the light. */
    public val TO_LIGHT: Vector3fc = Vector3f(1f, 0.85f, 0.15f)

    /** R, the light ray mirrored about N. */
    public val REFLECTED: Vector3fc = Vector3f(1f, 0.35f, 0.75f)

    /** H = normalize(L + V), Blinn-Phong's half vector, drawn instead of R when the highlight is N·H. */
    public val HALFWAY: Vector3fc = Vector3f(0.7f, 0.5f, 1f)

    /** V, towards the eye (seen end-on from the eye itself). */
    public val TO_EYE: Vector3fc = Vector3f(0.3f, 0.85f, 1f)
}
