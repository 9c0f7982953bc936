# R8 rules for the release APK (aapt2 adds the keep rules for manifest components).
-dontwarn org.jetbrains.annotations.**
-dontwarn java.lang.invoke.StringConcatFactory
# The renderer entry point keeps its name so a crash trace and dexdump name it.
-keepnames class ua.lab4.gles.app.gl.GlesRenderer
-keepnames class ua.lab4.gles.app.MainActivity
# JOML's defaults, known to R8 so it drops the code they switch off. NO_UNSAFE: plain Java copies instead of
# sun.misc.Unsafe, which Android only reaches through hidden API; the copies are what JOML falls back to anyway.
-assumevalues class org.joml.Options {
  static boolean DEBUG return false;
  static boolean NO_UNSAFE return true;
  static boolean FORCE_UNSAFE return false;
  static boolean FASTMATH return false;
  static boolean SIN_LOOKUP return false;
  static boolean USE_MATH_FMA return false;
}
# Kotlin's checks that a parameter or a platform (Java) value is not null: Android never passes null where the code
# says non-null, and a null would still fail at its first use. `!!` (Intrinsics.checkNotNull) keeps failing at once.
-assumenosideeffects class kotlin.jvm.internal.Intrinsics {
  public static void checkNotNullParameter(...);
  public static void checkParameterIsNotNull(...);
  public static void checkNotNullExpressionValue(...);
  public static void checkExpressionValueIsNotNull(...);
}
# The release build is never debuggable (no android:debuggable in its manifest, in Maven's build as in AGP's), so the
# checking GL (CheckedGl, each call followed by glGetError) is dead code there: R8 drops it.
-assumevalues class ua.lab4.gles.app.gl.GlStartup {
  public static boolean debuggable(android.content.Context) return false;
}
