//! Bearer-token authentication: servers check `authorization: Bearer TOKEN` on every call but
//! health probes; clients made with [`crate::traced`] send the process's token. A server that
//! would listen beyond loopback without a token refuses to start unless told explicitly.
use crate::layers::{AroundCall, CallFuture, CallLayer, RateLimitedLog};
use std::net::SocketAddr;
use std::path::PathBuf;

/// A credential: never printed (its `Debug` is `***`).
#[derive(Clone, PartialEq, Eq)]
pub struct Secret(String);

impl Secret {
    pub fn expose(&self) -> &str {
        &self.0
    }
}

impl std::fmt::Debug for Secret {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("***")
    }
}

/// Environment variable holding the token itself (servers and clients).
pub const TOKEN_ENV: &str = "STAR_AUTH_TOKEN";
/// Environment variable naming a file that holds the token (servers and clients).
pub const TOKEN_FILE_ENV: &str = "STAR_AUTH_TOKEN_FILE";

/// How a server authenticates its callers.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct AuthSettings {
    /// File holding the bearer token every caller must send (`authorization: Bearer
    /// TOKEN`); or set STAR_AUTH_TOKEN. Health checks need none. Required to listen beyond
    /// loopback, unless --allow-unauthenticated.
    #[arg(long, env = TOKEN_FILE_ENV)]
    pub auth_token_file: Option<PathBuf>,
    /// Serve a non-loopback address without authentication (a private network whose every
    /// peer is trusted, e.g. compose's internal one).
    #[arg(long, env = "STAR_ALLOW_UNAUTHENTICATED")]
    pub allow_unauthenticated: bool,
}

impl AuthSettings {
    /// The token: the file's contents (trimmed), else STAR_AUTH_TOKEN; None when neither
    /// is set or both are empty. The error names the file, never its contents.
    pub fn token(&self) -> anyhow::Result<Option<Secret>> {
        token_from(
            self.auth_token_file.as_deref(),
            std::env::var(TOKEN_ENV).ok(),
        )
    }

    /// Refuses a listener beyond loopback without a token or mutual TLS, unless allowed
    /// explicitly.
    pub fn check_bind(
        &self,
        addr: SocketAddr,
        token: Option<&Secret>,
        mutual_tls: bool,
    ) -> anyhow::Result<()> {
        anyhow::ensure!(
            addr.ip().is_loopback() || token.is_some() || mutual_tls || self.allow_unauthenticated,
            "refusing to serve {addr} without authentication: give a token \
             (--auth-token-file FILE, or STAR_AUTH_TOKEN) or a client CA (--tls-client-ca), \
             listen on loopback, or pass --allow-unauthenticated on a trusted network"
        );
        Ok(())
    }
}

fn token_from(
    file: Option<&std::path::Path>,
    env: Option<String>,
) -> anyhow::Result<Option<Secret>> {
    let raw = match file {
        Some(path) => std::fs::read_to_string(path).map_err(|e| {
            anyhow::anyhow!("cannot read the auth token file {}: {e}", path.display())
        })?,
        None => env.unwrap_or_default(),
    };
    let token = raw.trim();
    anyhow::ensure!(
        token.is_empty() || token.bytes().all(|b| b.is_ascii_graphic()),
        "the auth token must be printable ASCII without spaces"
    );
    Ok((!token.is_empty()).then(|| Secret(token.to_owned())))
}

/// The token this process sends as a client (STAR_AUTH_TOKEN_FILE, else STAR_AUTH_TOKEN),
/// read once; None when unset or unreadable (then calls go without one, and a server that
/// needs one says UNAUTHENTICATED).
pub fn client_token() -> Option<&'static tonic::metadata::MetadataValue<tonic::metadata::Ascii>> {
    static TOKEN: std::sync::OnceLock<
        Option<tonic::metadata::MetadataValue<tonic::metadata::Ascii>>,
    > = std::sync::OnceLock::new();
    TOKEN
        .get_or_init(|| {
            let file = std::env::var_os(TOKEN_FILE_ENV).map(PathBuf::from);
            match token_from(file.as_deref(), std::env::var(TOKEN_ENV).ok()) {
                Ok(token) => token.and_then(|t| {
                    let mut value: tonic::metadata::MetadataValue<tonic::metadata::Ascii> =
                        format!("Bearer {}", t.expose()).parse().ok()?;
                    // Kept out of HTTP/2 header tables and debug logs.
                    value.set_sensitive(true);
                    Some(value)
                }),
                Err(e) => {
                    tracing::warn!(error = %e, "no client auth token");
                    None
                }
            }
        })
        .as_ref()
}

/// Answers UNAUTHENTICATED to every call without `authorization: Bearer TOKEN` (compared in
/// constant time), health checks excepted.
#[derive(Debug, Clone)]
pub struct BearerAuth {
    expected: std::sync::Arc<Vec<u8>>,
}

pub type BearerAuthLayer = CallLayer<BearerAuth>;

static UNAUTHENTICATED: RateLimitedLog =
    RateLimitedLog::new("calls refused: no valid bearer token");

impl BearerAuthLayer {
    pub fn new(token: &Secret) -> Self {
        CallLayer::of(BearerAuth {
            expected: std::sync::Arc::new(format!("Bearer {}", token.expose()).into_bytes()),
        })
    }
}

impl AroundCall for BearerAuth {
    fn around<B>(
        &self,
        req: http::Request<B>,
        next: impl FnOnce(http::Request<B>) -> CallFuture,
    ) -> CallFuture {
        use subtle::ConstantTimeEq as _;
        if req.uri().path().starts_with("/grpc.health.v1.Health/") {
            return next(req);
        }
        let presented = req
            .headers()
            .get(http::header::AUTHORIZATION)
            .map(http::HeaderValue::as_bytes)
            .unwrap_or_default();
        if bool::from(presented.ct_eq(self.expected.as_slice())) {
            return next(req);
        }
        UNAUTHENTICATED.note(req.uri().path());
        Box::pin(async {
            Ok(tonic::Status::unauthenticated(
                "missing or wrong bearer token (authorization: Bearer TOKEN)",
            )
            .into_http())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_token_comes_from_the_file_first_and_is_never_printed() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("token");
        std::fs::write(&file, "s3cret\n").unwrap();
        let t = token_from(Some(&file), Some("other".into()))
            .unwrap()
            .unwrap();
        assert_eq!(t.expose(), "s3cret");
        assert_eq!(format!("{t:?}"), "***");
        assert_eq!(
            token_from(None, Some("env-token".into()))
                .unwrap()
                .unwrap()
                .expose(),
            "env-token"
        );
        assert_eq!(token_from(None, Some("  ".into())).unwrap(), None);
        assert_eq!(token_from(None, None).unwrap(), None);
        let missing = token_from(Some(&dir.path().join("nope")), None).unwrap_err();
        assert!(missing.to_string().contains("nope"), "{missing}");
        assert!(token_from(None, Some("a b".into())).is_err());
    }

    #[test]
    fn beyond_loopback_a_token_or_an_explicit_yes_is_needed() {
        let settings = AuthSettings::default();
        let token = Secret("t".into());
        let loopback: SocketAddr = "127.0.0.1:0".parse().unwrap();
        let everywhere: SocketAddr = "0.0.0.0:50051".parse().unwrap();
        assert!(settings.check_bind(loopback, None, false).is_ok());
        assert!(
            settings
                .check_bind("[::1]:0".parse().unwrap(), None, false)
                .is_ok()
        );
        let e = settings
            .check_bind(everywhere, None, false)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--auth-token-file") && e.contains("0.0.0.0:50051"),
            "{e}"
        );
        assert!(settings.check_bind(everywhere, Some(&token), false).is_ok());
        assert!(
            settings.check_bind(everywhere, None, true).is_ok(),
            "mutual TLS authenticates"
        );
        let allowed = AuthSettings {
            allow_unauthenticated: true,
            ..AuthSettings::default()
        };
        assert!(allowed.check_bind(everywhere, None, false).is_ok());
    }
}
